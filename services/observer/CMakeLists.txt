add_executable(servo-observer main.cpp)
target_link_libraries(servo-observer PRIVATE servo_service servo_wire servo_warnings)
