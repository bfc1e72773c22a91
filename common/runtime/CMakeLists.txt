# Real-time runtime: periodic absolute-time loops, latency statistics, thread
# real-time setup, stop signals, systemd notification. No DDS dependency.
file(GLOB servo_runtime_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(servo_runtime STATIC ${servo_runtime_sources})
target_include_directories(servo_runtime PUBLIC ${SERVO_SOURCE_DIR}/common)
target_link_libraries(servo_runtime PUBLIC spdlog::spdlog Threads::Threads PRIVATE servo_warnings)

# sd_notify when libsystemd is there; compiled out otherwise.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(SERVO_LIBSYSTEMD QUIET IMPORTED_TARGET libsystemd)
endif()
if(SERVO_LIBSYSTEMD_FOUND)
  target_link_libraries(servo_runtime PRIVATE PkgConfig::SERVO_LIBSYSTEMD)
  target_compile_definitions(servo_runtime PRIVATE SERVO_HAVE_SYSTEMD=1)
else()
  target_compile_definitions(servo_runtime PRIVATE SERVO_HAVE_SYSTEMD=0)
endif()
