# A broken controller: from 3 s on its current command is NaN.
input_wait_fraction_of_period: 0.5
fault_injection: nan
fault_from_cycle: 3000
fault_current_a: 0
