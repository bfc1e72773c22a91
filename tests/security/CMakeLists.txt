# DDS Security and two hosts: credentials, intruders, monitor, tampering,
# lockstep with security, and the system across two network namespaces.
# Each test has its own DDS domain (200-209), bounds every wait and ends only
# the processes it started. Timeouts are generous: creating the credentials
# (openssl, nine identities) took over 60 s on this machine under load.
add_executable(security_probe security_probe.cpp)
target_link_libraries(security_probe PRIVATE servo_service servo_warnings)

# The Cyclone DDS intruder: from the project's IDL alone (idlc -t, no type
# information), no identity. Debian's cyclonedds-dev.
find_package(CycloneDDS QUIET)
find_program(CYCLONE_IDLC idlc)
set(cyclone_intruder "")
if(CycloneDDS_FOUND AND CYCLONE_IDLC)
  set(cyclone_generated ${CMAKE_CURRENT_BINARY_DIR}/cyclone_types)
  set(cyclone_sources "")
  foreach(type OperatorCommand DriveCommand RigState)
    add_custom_command(
      OUTPUT ${cyclone_generated}/${type}.c ${cyclone_generated}/${type}.h
      COMMAND ${CMAKE_COMMAND} -E make_directory ${cyclone_generated}
      COMMAND ${CYCLONE_IDLC} -t -l c -o ${cyclone_generated} ${SERVO_SOURCE_DIR}/idl/${type}.idl
      DEPENDS ${SERVO_SOURCE_DIR}/idl/${type}.idl
      COMMENT "idlc ${type}.idl (Cyclone DDS, no type information)")
    list(APPEND cyclone_sources ${cyclone_generated}/${type}.c)
  endforeach()
  add_executable(cyclone_intruder cyclone_intruder.c ${cyclone_sources})
  target_include_directories(cyclone_intruder PRIVATE ${cyclone_generated})
  target_link_libraries(cyclone_intruder PRIVATE CycloneDDS::ddsc)
  set(cyclone_intruder $<TARGET_FILE:cyclone_intruder>)
else()
  message(WARNING "cyclonedds-dev not found: security.intruder_is_not_matched will fail "
                  "(deploy/install-deps.sh installs it)")
endif()

set(security_test_env
  "SERVO_BIN=${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
  "SERVO_SOURCE=${SERVO_SOURCE_DIR}"
  "SECURITY_PROBE=$<TARGET_FILE:security_probe>"
  "CYCLONE_INTRUDER=${cyclone_intruder}")

function(add_security_test name script domain timeout)
  add_test(NAME security.${name}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${script}
           WORKING_DIRECTORY ${SERVO_SOURCE_DIR})
  set_tests_properties(security.${name} PROPERTIES
    ENVIRONMENT "${security_test_env};SERVO_DDS_DOMAIN=${domain}"
    TIMEOUT ${timeout} LABELS "security;process")
endfunction()

add_security_test(credentials_are_signed_and_exact credentials.sh 200 300)
add_security_test(bad_files_stop_services_at_start bad_files.sh 201 600)
add_security_test(intruder_is_not_matched intruder.sh 202 900)
# Two network namespaces, a veth pair and tcpdump: alone, so no other test's
# load slows the handshakes it waits for.
add_security_test(two_hosts_over_veth two_hosts.sh 204 1500)
set_tests_properties(security.two_hosts_over_veth PROPERTIES RUN_SERIAL TRUE)
# Lockstep with ENCRYPT on loopback (shared memory and UDP) equals
# servo-experiment: registered once the lockstep waits became exact (3 of 3
# runs passed, 42-62 s, one beside another test, max |diff| 0 rad; before,
# 1 of 3).
add_security_test(lockstep_with_encrypt_reproduces_in_process lockstep.sh 203 900)
