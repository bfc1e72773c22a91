# The simulated CiA 402 drive of servo-can-drive-sim, and the template for a
# real one: set node_id and bitrate to the drive's, the encoder counts to its
# encoders' (motor: 0x6064/0x606C increments a motor revolution; load: the
# second encoder at 0x60E4:1/0x60E5:1), rated current/torque to 0x6075/0x6076.
node_id: 1
bitrate_bps: 1000000
mode: cst
# A 17-bit motor encoder and a 23-bit load encoder (absolute encoders of
# these resolutions are common on servo motors and load-side axes).
encoder_counts_per_rev_motor: 131072
encoder_counts_per_rev_load: 8388608
gear_ratio: 170
# Table 1: rated torque 7.4 N·m at c_t = 1.11 N·m/A.
rated_current_a: 6.667
rated_torque_nm: 7.4
# 0x6072: 3000 per mille of rated torque = 20 A, the rig's current limit.
max_torque_per_mille: 3000
heartbeat_producer_ms: 10
heartbeat_consumer_ms: 50
sdo_timeout_ms: 200
boot_timeout_ms: 2000
# Real time: how long after SYNC the bridge waits for the TPDOs. At 1 Mbit/s
# SYNC + the three TPDOs take at most 0.43 ms of wire time.
tpdo_timeout_us: 800
# The drive's own safe stop when its master is lost (servo-node or the
# bridge killed or frozen): no RPDO for rpdo_deadline_ms (0x1400:5) is a
# fault (EMCY 0x8250) whose reaction is a quick-stop ramp at this motor
# deceleration (0x6085, 0x605E = 2), then disable; latched until a fault
# reset. Lockstep turns the deadline off (the master pauses when it is slow).
# 50 ms, as the bridge's heartbeat consumer time: this VM stalls a real-time
# thread for up to ~10 ms (bench/node/realtime_node.sh, cyclictest); a real
# drive on a real-time kernel can take 5-10 ms.
rpdo_deadline_ms: 50
quick_stop_deceleration_rad_s2: 2000
# Default map: 4 frames a cycle beside SYNC, every one synchronous (type 1).
rpdo:
  - number: 1
    objects: [controlword, target_torque]
tpdo:
  - number: 1
    objects: [statusword, current_actual, torque_actual]
  - number: 2
    objects: [position_actual, velocity_actual]
  - number: 3
    objects: [load_position, load_velocity]
