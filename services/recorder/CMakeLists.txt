# servo-recorder: every servo topic of a running system to MCAP, beside the real-time services.
# BusRecorder (the readers, the stamps) is a library of its own: servo-foxglove serves what it
# takes, stamped the same way, through a wire::TraceSession on a live sink.
add_library(servo_bus_recorder STATIC bus_recorder.cpp)
target_include_directories(servo_bus_recorder PUBLIC ${SERVO_SOURCE_DIR}/services)
target_link_libraries(servo_bus_recorder PUBLIC servo_service servo_wire PRIVATE servo_warnings)

add_executable(servo-recorder main.cpp)
target_link_libraries(servo-recorder PRIVATE servo_bus_recorder CLI11::CLI11 servo_warnings)
target_compile_definitions(servo-recorder PRIVATE SERVO_VERSION="${PROJECT_VERSION}")
