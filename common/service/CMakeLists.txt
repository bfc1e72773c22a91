# What every service shares: the system file, command-line conventions, the
# heartbeat and the start barrier.
file(GLOB servo_service_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(servo_service STATIC ${servo_service_sources})
target_include_directories(servo_service PUBLIC ${SERVO_SOURCE_DIR}/common)
target_link_libraries(servo_service
  PUBLIC servo_dds servo_runtime servo_experiment servo_config servo_wire servo_components
         spdlog::spdlog CLI11::CLI11
  PRIVATE servo_warnings)
