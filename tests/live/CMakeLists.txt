# servo-foxglove: its pure parts (common/live) as unit tests, and the server itself checked by
# Foxglove's own client library (npm) against a lockstep run.
add_executable(servo_live_tests cdr_layout_test.cpp client_queue_test.cpp decimated_channels_test.cpp
               foxglove_protocol_test.cpp
               live_sink_test.cpp minmax_decimator_test.cpp)
target_link_libraries(servo_live_tests
  PRIVATE servo_live servo_wire servo_cdr servo_allocation_counter nlohmann_json::nlohmann_json
          GTest::gtest_main servo_warnings)
# One ctest for the binary: gtest_discover_tests (CMake 3.25) cannot give its tests two labels.
add_test(NAME live.unit_tests COMMAND servo_live_tests)
set_tests_properties(live.unit_tests PROPERTIES TIMEOUT 60 LABELS "unit;live")

find_program(SERVO_NODE_EXECUTABLE node)
find_program(SERVO_NPM_EXECUTABLE npm)
if(NOT SERVO_NODE_EXECUTABLE OR NOT SERVO_NPM_EXECUTABLE)
  message(WARNING "node/npm not found: the live (Foxglove client) checks are not registered")
  return()
endif()

add_test(NAME live.setup COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_setup.sh)
set_tests_properties(live.setup PROPERTIES FIXTURES_SETUP live_npm TIMEOUT 600 LABELS "live;unit")

# Each runs in its own DDS domain (190-199) and port (28000 + domain), bounds its waits and ends
# only the processes it started.
function(add_live_test name script domain timeout)
  add_test(NAME live.${name}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${script} ${ARGN}
           WORKING_DIRECTORY ${SERVO_SOURCE_DIR})
  set_tests_properties(live.${name} PROPERTIES
    ENVIRONMENT "SERVO_BIN=${CMAKE_RUNTIME_OUTPUT_DIRECTORY};SERVO_SOURCE=${SERVO_SOURCE_DIR};SERVO_DDS_DOMAIN=${domain}"
    FIXTURES_REQUIRED live_npm TIMEOUT ${timeout} LABELS "live;process")
endfunction()

add_live_test(lockstep_run_matches_trace lockstep_run.sh 190 300)
# A bad client is refused or closed with its reason while a good one is served on.
set(live_domain 191)
foreach(kind subprotocol json channel big binary many)
  add_live_test(bad_client_${kind} bad_client.sh ${live_domain} 180 ${kind})
  math(EXPR live_domain "${live_domain} + 1")
endforeach()
# A client that stops reading for 5 s: drops in STATUS= and the log, memory bounded.
add_live_test(stalled_client_costs_only_its_own_samples stalled_client.sh 197 180)
# servo/rig/state decimated to 50 Hz: each interval's min and max of every field, as the trace's.
add_live_test(minmax_decimation_keeps_every_extreme minmax_run.sh 188 300)
# On an address that is not loopback: TLS only, checked from another network namespace.
add_live_test(tls_serves_another_host tls_remote.sh 189 300)
# Under DDS Security: the monitor identity serves, and may not command.
if(TARGET security_probe)
  add_live_test(secure_monitor_reads_and_may_not_command secure_monitor.sh 198 900)
  set_property(TEST live.secure_monitor_reads_and_may_not_command APPEND PROPERTY ENVIRONMENT
               "SECURITY_PROBE=$<TARGET_FILE:security_probe>")
endif()
