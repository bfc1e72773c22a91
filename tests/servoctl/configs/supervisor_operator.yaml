# config/services/supervisor.yaml with `start: operator`: IDLE (no current)
# until servoctl arm + start.
watchdog_periods: 5
fallback_controller: pid
start: operator
reject_current_above_a: 1000
output_wait_fraction_of_period: 0.6
