add_executable(servo-can-bridge main.cpp)
target_link_libraries(servo-can-bridge PRIVATE servo_can_bridge_rig servo_wire servo_warnings)
