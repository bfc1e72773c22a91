add_executable(bench_control bench_control.cpp)
target_link_libraries(bench_control PRIVATE servo_experiment benchmark::benchmark servo_warnings)
target_compile_definitions(bench_control PRIVATE SERVO_CONFIG_DIR="${SERVO_CONFIG_DIR}")
