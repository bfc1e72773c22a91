# The sweep (grid runner, CSV, heat maps) is a library so that its tests
# can run it without the executable.
add_library(servo_sweep STATIC sweep.cpp)
target_include_directories(servo_sweep PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(servo_sweep PUBLIC servo_experiment PRIVATE servo_plot servo_runtime
  servo_warnings)

add_executable(servo-experiment main.cpp)
target_link_libraries(servo-experiment PRIVATE servo_experiment servo_sweep servo_runtime
  spdlog::spdlog CLI11::CLI11 servo_warnings)
# --trace and --plots.
target_link_libraries(servo-experiment PRIVATE servo_wire servo_plot)
