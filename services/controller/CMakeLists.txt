add_executable(servo-controller main.cpp)
target_link_libraries(servo-controller PRIVATE servo_service servo_wire servo_warnings)
