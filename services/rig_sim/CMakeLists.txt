add_executable(servo-rig-sim main.cpp)
target_link_libraries(servo-rig-sim PRIVATE servo_service servo_wire servo_warnings)
