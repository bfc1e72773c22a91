# The simulated rig with every service, stepped cycle by cycle: cycle k+1
# starts only when every service has published for cycle k. As fast as the
# machine allows, and reproduces servo-experiment exactly.
mode: lockstep
period_s: 0.001
rig_program: servo-rig-sim
controllers: [dsftsc_feso, dsftsc, dsc, pid]
services:
  rig: ../services/rig_sim.yaml
  observer: ../services/observer.yaml
  controller: ../services/controller.yaml
  supervisor: ../services/supervisor.yaml
dds_profile: ../dds/loopback_profile.xml
startup_timeout_s: 20
lockstep_timeout_s: 5
