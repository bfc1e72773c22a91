# servo-recorder: every servo topic of a running system to MCAP, beside the real-time services.
add_executable(servo-recorder main.cpp bus_recorder.cpp)
target_include_directories(servo-recorder PRIVATE ${SERVO_SOURCE_DIR}/services)
target_link_libraries(servo-recorder PRIVATE servo_service servo_bridge CLI11::CLI11 servo_warnings)
target_compile_definitions(servo-recorder PRIVATE SERVO_VERSION="${PROJECT_VERSION}")
