# config/services/supervisor.yaml with `start: operator`: IDLE (no current)
# until servoctl arm + start.
watchdog_periods: 5
# A missing sample of the driving controller holds its last current this
# many periods (jitter), then 0 A until it is back or the watchdog acts.
hold_last_current_periods: 4
fallback_controller: pid
start: operator
reject_current_above_a: 1000
output_wait_fraction_of_period: 0.6
