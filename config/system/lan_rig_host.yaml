# The lockstep system across two hosts on a LAN, as seen from the rig host (servo-rig-sim).
# Both hosts' files list the same services; each host starts its own.
mode: lockstep
period_s: 0.001
rig_program: servo-rig-sim
controllers: [dsftsc_feso, pid]
services:
  rig: ../services/rig_sim.yaml
  observer: ../services/observer.yaml
  controller: ../services/controller.yaml
  supervisor: ../services/supervisor.yaml
dds_profile: ../dds/lan_profile.xml
dds_profile_name: servo_lan_rig_host
network: lan
startup_timeout_s: 20
lockstep_timeout_s: 5
# DDS Security for every participant: the directory holds what
# deploy/security/make_credentials.sh writes (identity_ca.pem,
# permissions_ca.pem, governance_*.p7s, ROLE/{cert,key}.pem, permissions.p7s).
security:
  directory: /etc/servo/security
  protection: encrypt
