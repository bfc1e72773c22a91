# config/experiments/sine.yaml run for an hour: servo-node in lockstep, with no reader to pace it,
# runs 600 s of it in about 3 s here, so a test that signals it mid-run needs a longer one.
name: sine_hour
kind: closed_loop
duration_s: 3600
base_period_s: 0.001
rig: ../../../config/rig/test_rig.yaml
nominal_rig: ../../../config/rig/test_rig.yaml
observer: ../../../config/observer/paper_6_1.yaml
controller_set: ../../../config/controllers/paper_6_1.yaml
controllers: [dsftsc_feso, pid]
reference:
  kind: sine
  amplitude_rad: 1.0471975511965976
  frequency_rad_s: 1.5707963267948966
  phase_rad: 1.0
limits:
  current_limit_a: 20
  speed_limit_rpm: 3000
  overspeed_trip_s: 0.2
metrics:
  from_s: 1.0
