# The sweep of servo-experiment (services/experiment/sweep.*).
file(GLOB experiment_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(experiment_tests ${experiment_tests})
target_link_libraries(experiment_tests PRIVATE servo_sweep GTest::gtest_main servo_warnings)
target_compile_definitions(experiment_tests PRIVATE SERVO_CONFIG_DIR="${SERVO_CONFIG_DIR}")
gtest_discover_tests(experiment_tests DISCOVERY_TIMEOUT 30)
servo_gtest_labels(experiment_tests unit)

# The command line end to end: bad flags refused with status 2, naming the flag.
add_test(NAME experiment.refuses_bad_command_lines
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/refusals.sh
         WORKING_DIRECTORY ${SERVO_SOURCE_DIR})
set_tests_properties(experiment.refuses_bad_command_lines PROPERTIES
  ENVIRONMENT "SERVO_BIN=${CMAKE_RUNTIME_OUTPUT_DIRECTORY};SERVO_SOURCE=${SERVO_SOURCE_DIR}"
  TIMEOUT 120 LABELS "experiment;process")

add_test(NAME experiment.progress_line_on_a_terminal_only
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/progress.sh
         WORKING_DIRECTORY ${SERVO_SOURCE_DIR})
set_tests_properties(experiment.progress_line_on_a_terminal_only PROPERTIES
  ENVIRONMENT "SERVO_BIN=${CMAKE_RUNTIME_OUTPUT_DIRECTORY};SERVO_SOURCE=${SERVO_SOURCE_DIR}"
  TIMEOUT 120 LABELS "experiment;process")
