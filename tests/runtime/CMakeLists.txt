# Real-time runtime tests and the system file: no DDS traffic, no wall-clock
# speed assertions.
add_executable(servo_runtime_tests
  child_process_test.cpp
  latency_statistics_test.cpp
  parallel_tasks_test.cpp
  periodic_loop_test.cpp
  realtime_test.cpp
  spsc_ring_test.cpp
  stop_signals_test.cpp
  system_config_test.cpp
  systemd_notify_test.cpp)
target_link_libraries(servo_runtime_tests PRIVATE servo_runtime servo_service GTest::gtest_main servo_warnings)
target_compile_definitions(servo_runtime_tests PRIVATE SERVO_CONFIG_DIR="${SERVO_CONFIG_DIR}")
gtest_discover_tests(servo_runtime_tests PROPERTIES TIMEOUT 60)
servo_gtest_labels(servo_runtime_tests unit runtime PROCESS "^ChildProcess\\.")
