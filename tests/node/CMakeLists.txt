# servo-node as a process: its topics, its own trace, and the tools around
# it while it runs in real time. Each test runs in its own DDS domain
# (180-189), bounds its loops in count and time, and signals only the
# processes it started.
set(node_test_env
  "SERVO_BIN=${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
  "SERVO_SOURCE=${SERVO_SOURCE_DIR}")

function(add_node_test name script domain timeout)
  add_test(NAME node.${name}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${script} ${ARGN}
           WORKING_DIRECTORY ${SERVO_SOURCE_DIR})
  set_tests_properties(node.${name} PROPERTIES
    ENVIRONMENT "${node_test_env};SERVO_DDS_DOMAIN=${domain}"
    TIMEOUT ${timeout} LABELS "node;process")
endfunction()

add_node_test(refuses_a_per_process_system refuses_per_process_system.sh 180 60)
add_node_test(sigterm_stops_under_control sigterm_stop.sh 183 120)
# Its second half runs in real time: alone on the machine.
set_tests_properties(node.sigterm_stops_under_control PROPERTIES RUN_SERIAL TRUE)
find_program(SERVO_NODE_EXECUTABLE node)
find_program(SERVO_NPM_EXECUTABLE npm)
if(SERVO_NODE_EXECUTABLE AND SERVO_NPM_EXECUTABLE)
  add_node_test(own_trace_matches_in_process own_trace.sh 181 300)
  add_node_test(tools_work_in_real_time realtime_tools.sh 182 300)
  set_tests_properties(node.own_trace_matches_in_process node.tools_work_in_real_time
                       PROPERTIES FIXTURES_REQUIRED mcap_node)
  # Alone on the machine: its control thread runs SCHED_FIFO at 1 kHz.
  set_tests_properties(node.tools_work_in_real_time PROPERTIES RUN_SERIAL TRUE)
  # Its stall check bounds what a subscriber could do to the cycle (hold it
  # for the 2 s of the stall), not the deadline misses, which this VM's
  # steal sets (bench/node/realtime_node.sh): it printed them beside the
  # window before the stall instead.
endif()
