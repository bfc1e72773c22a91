# A deliberately bad controller: from 2 s on it commands 500 A.
input_wait_fraction_of_period: 0.5
fault_injection: huge_current
fault_from_cycle: 2000
fault_current_a: 500
