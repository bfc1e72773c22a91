# Real-time runtime tests: no DDS, no wall-clock speed assertions.
add_executable(servo_runtime_tests
  latency_statistics_test.cpp
  periodic_loop_test.cpp
  realtime_test.cpp
  stop_signals_test.cpp
  systemd_notify_test.cpp)
target_link_libraries(servo_runtime_tests PRIVATE servo_runtime GTest::gtest_main servo_warnings)
gtest_discover_tests(servo_runtime_tests PROPERTIES TIMEOUT 60 LABELS runtime)
