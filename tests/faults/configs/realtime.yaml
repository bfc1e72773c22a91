# The fault matrix in real time: the shipped real-time system (sim_realtime),
# dsftsc_feso active and pid as fallback, with the recorder; the supervisor's
# watchdog and the rig's command timeout at 100 periods (see those files).
mode: realtime
period_s: 0.001
rig_program: servo-rig-sim
controllers: [dsftsc_feso, pid]
services:
  rig: rig_sim_realtime.yaml
  observer: ../../../config/services/observer.yaml
  controller: ../../../config/services/controller.yaml
  supervisor: supervisor_realtime.yaml
dds_profile: ../../../config/dds/loopback_profile.xml
# As sim_realtime: UDPv4 alone (a reader inside a shared-memory lock holds writers).
dds_profile_name: servo_loopback_udp
startup_timeout_s: 20
lockstep_timeout_s: 5
realtime:
  fifo_priority: 80
  lock_memory: true
  minimal_timer_slack: true
  dds_thread_priority: 70
  observer_priority: 60
  watcher_priority: 10
  # The first cycles the rig steps only when their command is back (as
  # lockstep does, each a period at least, so the observer keeps up) before
  # its 1 kHz clock starts: every process sends each topic for the first
  # time in them, and first sends are slow.
  handshake_cycles: 20
