add_executable(bench_can can_bench.cpp)
target_link_libraries(bench_can PRIVATE servo_can_drive_rig servo_can_drive_sim_loop servo_experiment
                      benchmark::benchmark servo_warnings)
target_compile_definitions(bench_can PRIVATE SERVO_CONFIG_DIR="${SERVO_CONFIG_DIR}")
