add_executable(servo-rig-sim main.cpp)
target_link_libraries(servo-rig-sim PRIVATE servo_service servo_bridge servo_warnings)
