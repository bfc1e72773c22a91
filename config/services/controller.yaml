# servo-controller: one process a controller instance (--id). The laws and
# their gains come from the experiment's controller set.
# Real-time mode: how long after a RigState to wait for the Reference and the
# DisturbanceEstimate of the same cycle before using the latest ones.
input_wait_fraction_of_period: 0.5
# Fault injection, for tests of the supervisor only: none | huge_current | nan.
fault_injection: none
fault_from_cycle: 0
fault_current_a: 0
