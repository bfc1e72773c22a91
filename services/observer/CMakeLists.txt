add_executable(servo-observer main.cpp)
target_link_libraries(servo-observer PRIVATE servo_service servo_bridge servo_warnings)
