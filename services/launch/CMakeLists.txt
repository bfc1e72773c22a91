add_executable(servo-launch main.cpp child_process.cpp run_collector.cpp)
target_include_directories(servo-launch PRIVATE ${SERVO_SOURCE_DIR}/services)
target_link_libraries(servo-launch PRIVATE servo_service servo_warnings)
# --trace (servo-recorder's file names) and --plots (servo-plot's library).
target_link_libraries(servo-launch PRIVATE servo_bridge servo_plot)
