# Runtime and DDS latency benchmarks (Google Benchmark); run by hand, not by ctest.
add_executable(servo_dds_round_trip_bench dds_round_trip_bench.cpp)
target_link_libraries(servo_dds_round_trip_bench
  PRIVATE servo_dds benchmark::benchmark servo_warnings)
target_compile_definitions(servo_dds_round_trip_bench PRIVATE
  SERVO_BENCH_PROFILE="${SERVO_CONFIG_DIR}/dds/loopback_profile.xml")

add_executable(servo_periodic_wakeup_bench periodic_wakeup_bench.cpp)
target_link_libraries(servo_periodic_wakeup_bench
  PRIVATE servo_runtime benchmark::benchmark servo_warnings)
