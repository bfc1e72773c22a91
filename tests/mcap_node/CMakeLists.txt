# Interoperability: traces written by servo_trace, checked by Foxglove's own TypeScript readers.
add_executable(servo-trace-selftest trace_selftest.cpp)
# service/command_line.h is header-only (CLI11): the servo command-line convention without DDS.
target_link_libraries(servo-trace-selftest
  PRIVATE servo_trace CLI11::CLI11 nlohmann_json::nlohmann_json servo_warnings)

find_program(SERVO_NODE_EXECUTABLE node)
find_program(SERVO_NPM_EXECUTABLE npm)
if(NOT SERVO_NODE_EXECUTABLE OR NOT SERVO_NPM_EXECUTABLE)
  message(WARNING "node/npm not found: MCAP Node.js checks are not registered")
  return()
endif()

set(mcap_node_script ${CMAKE_CURRENT_SOURCE_DIR}/run_node_checks.sh)
set(mcap_node_work ${CMAKE_CURRENT_BINARY_DIR}/work)

add_test(NAME mcap_node.setup COMMAND bash ${mcap_node_script} setup)
set_tests_properties(mcap_node.setup PROPERTIES FIXTURES_SETUP mcap_node TIMEOUT 600
                     LABELS process)

foreach(check indexed rotated kill sigterm)
  add_test(NAME mcap_node.${check}
           COMMAND bash ${mcap_node_script} ${check} $<TARGET_FILE:servo-trace-selftest>
                   ${mcap_node_work}/${check})
  set_tests_properties(mcap_node.${check} PROPERTIES FIXTURES_REQUIRED mcap_node TIMEOUT 180
                       LABELS process)
endforeach()

# deploy/foxglove/servo.json names only channels and fields the traces carry.
add_test(NAME mcap_node.foxglove_layout
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/foxglove_layout.sh $<TARGET_FILE:servo-experiment>
                 ${mcap_node_work}/foxglove_layout)
set_tests_properties(mcap_node.foxglove_layout PROPERTIES FIXTURES_REQUIRED mcap_node TIMEOUT 120
                     LABELS process)
