# The fault matrix's real-time rig: the shipped config/services/rig_sim.yaml
# with a 100-period command timeout (see supervisor_realtime.yaml here).
# servo-rig-sim: the simulated rig, the clock of the system.
# Drive side: a DriveCommand missing this many periods in a row (the
# supervisor died, froze or lost the bus) starts the drive's own quick stop;
# the first command_hold_periods of them hold the last current (real-time
# jitter), the rest apply 0 A. 20 periods, as the real-time supervisor's
# watchdog: the first cycles after start-up, when every process sends for the
# first time, run late by several periods on this machine (3, then 10, were
# too tight: the drive stopped at cycle 28 of a healthy start).
command_timeout_periods: 100
command_hold_periods: 2
# The drive's own plausibility bound: a command above it is rejected and
# counted (the drive's current limit, from the rig file, clamps the rest).
reject_current_above_a: 1000
# The quick stop (CiA 402 0x605A/0x6085 for a current-controlled drive): the
# motor speed follows a ramp to zero at this deceleration, tracked by a
# proportional current law clamped to the current limit; the drive disables
# at standstill, or at the latest after quick_stop_max_time_s. Latched until
# the commands show enable=false, then enable=true (reset, arm, start).
quick_stop_deceleration_rad_per_s2: 3000
quick_stop_speed_gain_a_per_rad_per_s: 0.2
quick_stop_standstill_rad_per_s: 5
quick_stop_max_time_s: 0.5
