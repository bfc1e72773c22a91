# The supervisor's decision logic: pure, no DDS, no clocks, no I/O.
file(GLOB servo_supervision_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(servo_supervision STATIC ${servo_supervision_sources})
target_include_directories(servo_supervision PUBLIC ${SERVO_SOURCE_DIR}/common)
target_link_libraries(servo_supervision PUBLIC servo_control PRIVATE servo_warnings)
