# The fault matrix in lockstep: the shipped services' configs, dsftsc_feso
# active and pid as fallback. A 0.4 s lockstep timeout (the rig declares the
# supervisor lost after 4 of them, 1.6 s): a 2 s freeze is then a loss, and
# the cases end in seconds. Lockstep runs here take well under 10 ms a cycle.
mode: lockstep
period_s: 0.001
rig_program: servo-rig-sim
controllers: [dsftsc_feso, pid]
services:
  rig: ../../../config/services/rig_sim.yaml
  observer: ../../../config/services/observer.yaml
  controller: ../../../config/services/controller.yaml
  supervisor: ../../../config/services/supervisor.yaml
dds_profile: ../../../config/dds/loopback_profile.xml
# As sim_lockstep: UDPv4 alone (a kill inside a shared-memory lock stalls peers).
dds_profile_name: servo_loopback_udp
startup_timeout_s: 20
lockstep_timeout_s: 0.4
