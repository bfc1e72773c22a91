# Each service's per-cycle logic as a component: pure (no DDS, clocks or
# I/O), composed by the service mains and by servo-node alike.
file(GLOB servo_components_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(servo_components STATIC ${servo_components_sources})
target_include_directories(servo_components PUBLIC ${SERVO_SOURCE_DIR}/common)
target_link_libraries(servo_components PUBLIC servo_control servo_supervision servo_runtime
  PRIVATE servo_warnings)
