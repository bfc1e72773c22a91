# The test rig of Table 1 (section 6.1), as simulated for the experiments of
# section 6.2. Table 1 gives the motor, reducer and load data; the rest is
# taken from section 4.3, as the paper gives nothing else:
# - motor side inertia = motor 0.000323 + reducer 0.000141 kg·m^2 (Table 1).
# - gear_ratio 170 (section 4.3): Table 1's reducer ratio 20 times the pinion
#   and gear-ring stage that Table 1 does not quote.
# - shaft stiffness 20 N·m/rad, backlash half width 0.005 rad, load friction
#   0.00255 N·m/kRPM: section 4.3.
# - c_b = 2000 /rad and the 20 A current limit: as in paper_simulation.yaml.
motor_inertia_kgm2: 0.000464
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
rated_speed_rpm: 3000
rated_torque_nm: 7.4
