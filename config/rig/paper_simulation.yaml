# The rig of section 4.3 (the paper's Matlab simulation), as the truth that
# servo-rig-sim and servo-experiment integrate (eq. 1-2).
# What the paper leaves open, and what is assumed here:
# - c_b (backlash_sharpness) is not given: 2000 /rad makes c_b*v = 10, a sharp
#   dead zone whose corners are rounded over ~0.5 mrad of motor angle.
# - the current limit is not given: 20 A, three times the rated current of
#   Table 1 (7.4 N·m / 1.11 N·m/A = 6.7 A), a usual peak rating for a PMSM drive.
# - the winding data (R, L, c_e) are listed for completeness; eq. (1) neglects
#   the current dynamics, and so does the model.
# - RK4 at 0.1 ms: the two-mass resonance is near 54 Hz, 0.1 ms is 1/190 of it.
motor_inertia_kgm2: 0.000323
load_inertia_kgm2: 10.7
motor_viscous_friction_nm_per_krpm: 0.015
load_viscous_friction_nm_per_krpm: 0.00255
torque_constant_nm_per_a: 1.11
gear_ratio: 170
shaft_stiffness_nm_per_rad: 20
backlash_half_width_rad: 0.005
backlash_sharpness_per_rad: 2000
current_limit_a: 20
integration_step_s: 0.0001
winding_resistance_ohm: 1.3
winding_inductance_h: 0.0375
back_emf_v_per_krpm: 67.2
