# Pure control algorithms: no DDS, no clocks, no I/O.
file(GLOB servo_control_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(servo_control STATIC ${servo_control_sources})
target_include_directories(servo_control PUBLIC ${SERVO_SOURCE_DIR}/common)
target_link_libraries(servo_control PUBLIC Eigen3::Eigen PRIVATE servo_warnings)
