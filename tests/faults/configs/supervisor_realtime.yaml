# The fault matrix's real-time supervisor: the shipped one
# (config/services/supervisor_realtime.yaml) with a 100-period watchdog.
# Per-process real time on this 2-core machine stalls a process for 20-40 ms
# now and then (measured: a 26-cycle gap in a 6 s run on an idle machine);
# the shipped 20 periods declare that a FAULT, as they must, which would end
# a case before its fault is injected. A freeze of 2 s is 2000 periods.
# servo-supervisor in real time (sim_realtime.yaml): reference generation, selection of the active
# controller, limits (from the experiment's `limits`), watchdog, DriveCommand.
# A rig or active-controller sample missing this many periods in a row is a
# watchdog event: the fallback controller takes over, or the motor stops.
# 20 ms in real time: the first cycles after start-up, when every process
# sends for the first time, run late by several periods on this machine.
watchdog_periods: 100
# A missing sample of the driving controller holds its last current this
# many periods (jitter), then 0 A until it is back or the watchdog acts.
hold_last_current_periods: 5
fallback_controller: pid          # "" for a safe stop instead
# auto: RUNNING from cycle 0 (experiments); operator: IDLE until servoctl arm + start.
start: auto
# Beyond these a command is garbage like NaN (rejected, never applied); between
# the limit and these it is clamped.
reject_current_above_a: 1000
# Real-time mode: how long after a RigState to wait for the controllers.
output_wait_fraction_of_period: 0.85
