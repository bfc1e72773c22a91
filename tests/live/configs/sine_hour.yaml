# sine_30s (tests/node/configs) for an hour: servo-node in lockstep runs 120 s of it in about
# 1 s when no reader paces it, which can be over before servo-foxglove's readers match; the test
# stops this run by SIGTERM once the client is done.
# Section 6.2.1: sine tracking.
# The printed reference "pi/3 sin(t pi/2 + 1]" is read as a one-character
# typo for x_d = (pi/3) sin(pi t / 2 + 1) rad: amplitude 60 degrees, period
# 4 s, phase 1 rad. The rig starts at rest at x_d(0); the first second is the
# start-up onto a moving reference and is not scored.
name: sine_hour_live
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
