# servo-can-bridge in the simulated CAN systems (config/system/can_sim_*.yaml):
# the simulated CiA 402 drive on a private virtual bus at the drive file's
# bitrate (1 Mbit/s, bit timing simulated), started and ended by the bridge.
drive: sim_drive.yaml
bus: vbus:auto
# Every frame the bridge sent and received, in candump -L format ("" for none).
candump_log: ""
simulated_drive:
  inject: []
# Drive side, as servo-rig-sim: a DriveCommand missing this many periods in a
# row stops the torque (target 0) until commands come back.
command_timeout_periods: 3
# A command above this is rejected and counted (the limits clamp the rest).
reject_current_above_a: 1000
# Lockstep: how long the bridge waits for the TPDOs after SYNC (the drive is
# another process; real time uses the drive file's tpdo_timeout_us).
lockstep_tpdo_timeout_ms: 1000
# Lockstep: the drive's heartbeat runs on the wall clock while lockstep pauses
# whenever a service is slow; a longer consumer time there (real time uses the
# drive file's heartbeat_consumer_ms).
lockstep_heartbeat_consumer_ms: 2000
