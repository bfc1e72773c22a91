# servo-node with the CAN drive bridge as its rig, stepped cycle by cycle:
# the simulated CiA 402 drive (another process) on a private bit-timed
# virtual bus; each cycle waits for the drive's TPDOs, not for a clock.
composition: single_process
mode: lockstep
period_s: 0.001
rig_program: servo-can-bridge
controllers: [dsftsc_feso, dsftsc, dsc, pid]
services:
  rig: ../drives/can_sim_bridge.yaml
  observer: ../services/observer.yaml
  controller: ../services/controller.yaml
  supervisor: ../services/supervisor.yaml
dds_profile: ../dds/loopback_profile.xml
startup_timeout_s: 20
lockstep_timeout_s: 5
