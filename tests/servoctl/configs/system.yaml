# servoctl's test system: lockstep, dsftsc_feso with the pid fallback, and a
# supervisor that waits in IDLE for the operator (servoctl arm, start).
mode: lockstep
period_s: 0.001
rig_program: servo-rig-sim
controllers: [dsftsc_feso, pid]
services:
  rig: ../../../config/services/rig_sim.yaml
  observer: ../../../config/services/observer.yaml
  controller: ../../../config/services/controller.yaml
  supervisor: supervisor_operator.yaml
dds_profile: ../../../config/dds/loopback_profile.xml
# As sim_lockstep: UDPv4 alone (a kill inside a shared-memory lock stalls peers).
dds_profile_name: servo_loopback_udp
startup_timeout_s: 20
lockstep_timeout_s: 2
