add_executable(servo-experiment main.cpp)
target_link_libraries(servo-experiment PRIVATE servo_experiment spdlog::spdlog servo_warnings)
