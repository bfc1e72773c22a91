# Every component in one process (servo-node), stepped cycle by cycle as
# fast as the machine allows: the cycle crosses no DDS hop, and every topic
# is still published (reliable, paced by its readers) for the tools.
# Reproduces servo-experiment exactly, like sim_lockstep.
composition: single_process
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
