# servo-recorder on real multi-process runs, its traces checked by Foxglove's TypeScript readers
# (tests/mcap_node, whose setup test installs them). Each test runs in its own DDS domain
# (170-179), bounds its loops in count and time, and signals only the processes it started.
set(recorder_test_env
  "SERVO_BIN=${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
  "SERVO_SOURCE=${SERVO_SOURCE_DIR}")

function(add_recorder_test name script domain timeout)
  add_test(NAME recorder.${name}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${script} ${ARGN}
           WORKING_DIRECTORY ${SERVO_SOURCE_DIR})
  set_tests_properties(recorder.${name} PROPERTIES
    ENVIRONMENT "${recorder_test_env};SERVO_DDS_DOMAIN=${domain}"
    TIMEOUT ${timeout} LABELS "recorder;process")
endfunction()

add_recorder_test(refuses_bad_command_lines bad_arguments.sh 173 60)

# The same condition tests/mcap_node registers its setup test (the fixture) under.
find_program(SERVO_NODE_EXECUTABLE node)
find_program(SERVO_NPM_EXECUTABLE npm)
if(NOT SERVO_NODE_EXECUTABLE OR NOT SERVO_NPM_EXECUTABLE)
  message(WARNING "node/npm not found: the recorder's trace checks are not registered")
  return()
endif()
add_recorder_test(launch_trace_matches_csv launch_trace.sh 170 300)
add_recorder_test(sigkill_leaves_readable_chunks sigkill.sh 171 300)
add_recorder_test(manual_run_rotates rotation.sh 172 300)
add_recorder_test(realtime_traces_on_the_wall_clock realtime_wall_clock.sh 174 180)
set_tests_properties(recorder.launch_trace_matches_csv recorder.sigkill_leaves_readable_chunks
                     recorder.manual_run_rotates recorder.realtime_traces_on_the_wall_clock
                     PROPERTIES FIXTURES_REQUIRED mcap_node)
# Its node runs SCHED_FIFO at 1 kHz: alone on the machine, as tests/node's real-time runs.
set_tests_properties(recorder.realtime_traces_on_the_wall_clock PROPERTIES RUN_SERIAL TRUE)
