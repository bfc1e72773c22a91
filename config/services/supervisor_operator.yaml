# The supervisor of a deployed system (node_deployed.yaml): as in
# supervisor_realtime.yaml, but it holds the motor at zero current until the
# operator's `servoctl arm` and `servoctl start`; a restarted process never
# comes back with authority by itself.
# A rig or active-controller sample missing this many periods in a row is a
# watchdog event: the fallback controller takes over, or the motor stops.
# 20 ms in real time: the first cycles after start-up, when every process
# sends for the first time, run late by several periods on this machine.
watchdog_periods: 20
# A missing sample of the driving controller holds its last current this
# many periods (jitter), then 0 A until it is back or the watchdog acts.
hold_last_current_periods: 5
fallback_controller: pid          # "" for a safe stop instead
# auto: RUNNING from cycle 0 (experiments); operator: IDLE until servoctl arm + start.
start: operator
# Beyond these a command is garbage like NaN (rejected, never applied); between
# the limit and these it is clamped.
reject_current_above_a: 1000
# Real-time mode: how long after a RigState to wait for the controllers.
output_wait_fraction_of_period: 0.85
