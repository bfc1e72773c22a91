# servo-launch's parts without DDS traffic: which processes a composition starts, which
# controllers a command line selects, the figures and JSON it writes; and the enum names.
add_executable(launch_tests launch_test.cpp)
target_link_libraries(launch_tests PRIVATE servo_launch_core GTest::gtest_main servo_warnings)
gtest_discover_tests(launch_tests DISCOVERY_TIMEOUT 30)
servo_gtest_labels(launch_tests unit launch)

# The command line end to end: refused before any process or file is made.
add_test(NAME launch.refuses_bad_command_lines
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bad_arguments.sh
         WORKING_DIRECTORY ${SERVO_SOURCE_DIR})
set_tests_properties(launch.refuses_bad_command_lines PROPERTIES
  ENVIRONMENT "SERVO_BIN=${CMAKE_RUNTIME_OUTPUT_DIRECTORY};SERVO_SOURCE=${SERVO_SOURCE_DIR}"
  TIMEOUT 60 LABELS "launch;process")
