# The CAN layer: frames, the bus interface, SocketCAN and the user-space
# virtual bus, bit timing, candump logs.
file(GLOB servo_can_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(servo_can STATIC ${servo_can_sources})
target_include_directories(servo_can PUBLIC ${SERVO_SOURCE_DIR}/common)
target_link_libraries(servo_can PUBLIC Threads::Threads rt PRIVATE servo_warnings)
