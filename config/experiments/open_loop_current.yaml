# The bare rig on a current profile, no controller: 1 A from 0.2 s, then
# from 2 s a 2 A sine at 2 Hz. Shows the two-mass resonance and the
# backlash crossings without any loop around them.
name: open_loop_current
kind: open_loop_current
duration_s: 4
base_period_s: 0.001
rig: ../rig/test_rig.yaml
limits:
  current_limit_a: 20
  speed_limit_rpm: 3000
current_profile:
  step_a: 1.0
  step_time_s: 0.2
  sine_amplitude_a: 2.0
  sine_frequency_rad_s: 12.566370614359172
  sine_start_s: 2.0
