# Unit tests of the MCAP trace writer, read back with the product's reader and its index check
# (Foxglove's reader checks the writer independently in tests/mcap_node).

add_executable(servo_trace_tests
  crc32_test.cpp
  mcap_writer_test.cpp
  trace_recorder_test.cpp
)
target_link_libraries(servo_trace_tests
  PRIVATE servo_trace servo_mcap_reader GTest::gtest_main servo_warnings)
gtest_discover_tests(servo_trace_tests DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 120)
# The SIGKILL test forks the recording child it kills.
servo_gtest_labels(servo_trace_tests unit PROCESS "^TraceRecorder\\.CompletedChunksSurviveSigkill$")
