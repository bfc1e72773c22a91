# config/services/controller.yaml made to misbehave: from cycle 2000 on this
# instance commands 500 A, which the supervisor clamps to the limit until the
# motor's overspeed trips it (FAULT).
input_wait_fraction_of_period: 0.5
fault_injection: huge_current
fault_from_cycle: 2000
fault_current_a: 500
