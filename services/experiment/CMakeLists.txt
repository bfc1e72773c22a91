add_executable(servo-experiment main.cpp)
target_link_libraries(servo-experiment PRIVATE servo_experiment servo_runtime spdlog::spdlog CLI11::CLI11
  servo_warnings)
# --trace and --plots.
target_link_libraries(servo-experiment PRIVATE servo_bridge servo_plot)
