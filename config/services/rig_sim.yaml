# servo-rig-sim: the simulated rig, the clock of the system.
# Drive side: a DriveCommand missing this many periods in a row (real-time
# mode) stops the motor: zero current until commands come back.
command_timeout_periods: 3
# The drive's own plausibility bound: a command above it is rejected and
# counted (the drive's current limit, from the rig file, clamps the rest).
reject_current_above_a: 1000
