# servoctl: its command line, text formats and operator-command rules (gtest,
# no DDS), and the tool against services started by hand (bash, one DDS
# domain a test in 160-169, every wait bounded, only its own PIDs killed).
add_executable(servoctl_tests servoctl_test.cpp)
target_link_libraries(servoctl_tests PRIVATE servoctl_core GTest::gtest_main servo_warnings)
gtest_discover_tests(servoctl_tests DISCOVERY_TIMEOUT 30)
servo_gtest_labels(servoctl_tests unit servoctl)

set(servoctl_test_env
  "SERVO_BIN=${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
  "SERVO_SOURCE=${SERVO_SOURCE_DIR}")

function(add_servoctl_test name script domain timeout)
  add_test(NAME servoctl.${name}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${script}
           WORKING_DIRECTORY ${SERVO_SOURCE_DIR})
  set_tests_properties(servoctl.${name} PROPERTIES
    ENVIRONMENT "${servoctl_test_env};SERVO_DDS_DOMAIN=${domain}"
    TIMEOUT ${timeout} LABELS "servoctl;process")
endfunction()

add_servoctl_test(command_line command_line.sh 160 60)
add_servoctl_test(operates_a_lockstep_system operate_lockstep.sh 161 120)
add_servoctl_test(resets_a_fault fault_reset.sh 162 120)
# `servoctl list` 20 times with every service up (issue 13): DDS domain 231.
add_servoctl_test(list_sees_every_service_every_time list_every_time.sh 231 90)
