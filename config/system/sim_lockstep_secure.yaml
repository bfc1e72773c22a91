# sim_lockstep.yaml with DDS Security (ENCRYPT): every service authenticates
# with its role's certificate and may use only the topics its permissions grant.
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
# DDS Security for every participant: the directory holds what
# deploy/security/make_credentials.sh writes (identity_ca.pem,
# permissions_ca.pem, governance_*.p7s, ROLE/{cert,key}.pem, permissions.p7s).
security:
  directory: /etc/servo/security
  protection: encrypt
