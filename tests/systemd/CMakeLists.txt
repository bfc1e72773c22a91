# The Debian package under the real systemd (label systemd): each test boots
# a throwaway systemd container (systemd-sandbox), installs the package built
# by systemd.package and checks one behaviour of issue 10. Skipped (77)
# without root or systemd-nspawn.
add_executable(servo_systemd_unit_tests watchdog_gate_test.cpp logging_test.cpp
                                        cpu_dma_latency_test.cpp)
target_link_libraries(servo_systemd_unit_tests PRIVATE servo_runtime GTest::gtest_main servo_warnings)
gtest_discover_tests(servo_systemd_unit_tests PROPERTIES TIMEOUT 60)
servo_gtest_labels(servo_systemd_unit_tests unit runtime systemd_unit)

# The shipped system and drive files of a deployment (issue 20): they load,
# and the real-time ones hold /dev/cpu_dma_latency.
if(TARGET servo_can_bridge_rig)
  add_executable(servo_deployed_system_files_tests deployed_system_files_test.cpp)
  target_link_libraries(servo_deployed_system_files_tests PRIVATE servo_can_bridge_rig
                        GTest::gtest_main servo_warnings)
  target_compile_definitions(servo_deployed_system_files_tests
                             PRIVATE SERVO_CONFIG_DIR="${SERVO_CONFIG_DIR}")
  gtest_discover_tests(servo_deployed_system_files_tests PROPERTIES TIMEOUT 60)
  servo_gtest_labels(servo_deployed_system_files_tests unit config systemd_unit)
endif()
# servo-node on can_node_socketcan.yaml, here (no CAN in this kernel, no
# can0): it stops before it runs, naming can0.
if(TARGET servo-node)
  add_test(NAME systemd.socketcan_node_stops_naming_can0
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/socketcan_node_unavailable.sh
           WORKING_DIRECTORY ${SERVO_SOURCE_DIR})
  set_tests_properties(systemd.socketcan_node_stops_naming_can0 PROPERTIES
    ENVIRONMENT "SERVO_BIN=${CMAKE_RUNTIME_OUTPUT_DIRECTORY};SERVO_SOURCE=${SERVO_SOURCE_DIR};SERVO_DDS_DOMAIN=227"
    TIMEOUT 120 LABELS "can;services;systemd_unit;process")
  # servo-node that cannot hold /dev/cpu_dma_latency: a warning and it runs,
  # or with cpu_dma_latency_required an error and it does not.
  add_test(NAME systemd.dma_latency_not_held_warns_or_stops
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/dma_latency_not_held.sh
           WORKING_DIRECTORY ${SERVO_SOURCE_DIR})
  set_tests_properties(systemd.dma_latency_not_held_warns_or_stops PROPERTIES
    ENVIRONMENT "SERVO_BIN=${CMAKE_RUNTIME_OUTPUT_DIRECTORY};SERVO_SOURCE=${SERVO_SOURCE_DIR};SERVO_DDS_DOMAIN=225"
    TIMEOUT 120 LABELS "runtime;systemd_unit;process" SKIP_RETURN_CODE 77)
endif()

# The shared tools sit beside the checkout (a worktree's too: /work/<tree>/..).
set(SERVO_SYSTEMD_SANDBOX ${SERVO_SOURCE_DIR}/../shared/tools/systemd-sandbox
    CACHE FILEPATH "systemd-sandbox: boots this machine's root filesystem as a systemd container")
set(runner ${CMAKE_CURRENT_SOURCE_DIR}/run_in_sandbox.sh)
set(packages ${CMAKE_CURRENT_BINARY_DIR}/packages)

add_test(NAME systemd.package COMMAND bash ${runner} package ${CMAKE_BINARY_DIR} ${packages})
set_tests_properties(systemd.package PROPERTIES FIXTURES_SETUP servo_deb TIMEOUT 1800
                     LABELS "systemd;system" RUN_SERIAL TRUE)

# Each boots its own container; one at a time keeps the 1 ms loops honest.
foreach(check verify start runs_until_stopped kill_controller watchdog can_node trace upgrade
              remove can_families dma_latency)
  add_test(NAME systemd.${check}
           COMMAND bash ${runner} ${check} ${SERVO_SYSTEMD_SANDBOX} ${packages}
                   ${SERVO_SOURCE_DIR}/tests/mcap_node)
  set_tests_properties(systemd.${check} PROPERTIES FIXTURES_REQUIRED servo_deb TIMEOUT 300
                       LABELS "systemd;system" RUN_SERIAL TRUE SKIP_RETURN_CODE 77)
endforeach()
set_tests_properties(systemd.trace PROPERTIES FIXTURES_REQUIRED "servo_deb;mcap_node")

# A fresh Debian 12 root (debootstrap) with only the package installed by apt, booted under
# systemd-nspawn: servo.target, a bare servoctl arm and start, servo-plot on the trace.
add_test(NAME systemd.fresh_machine
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fresh_machine.sh ${packages})
set_tests_properties(systemd.fresh_machine PROPERTIES FIXTURES_REQUIRED servo_deb TIMEOUT 900
                     LABELS "systemd;system" RUN_SERIAL TRUE SKIP_RETURN_CODE 77)
# kill_controller needs one process per service (servo-processes.target);
# their 1 ms real time does not hold on this machine (docs/deployment.md:
# the runs end in the rig's own stop), so it runs them in lockstep.
