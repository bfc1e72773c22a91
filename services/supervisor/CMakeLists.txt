add_executable(servo-supervisor main.cpp)
target_link_libraries(servo-supervisor PRIVATE servo_service servo_wire servo_supervision servo_warnings)
