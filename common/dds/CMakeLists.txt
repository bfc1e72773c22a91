# DDS foundation: verified local-only participants, typed writers/readers,
# discovery waits and wire-exact CDR serialization.
find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
# Comes with libfastrtps-dev; reads a profile file before Fast DDS does.
find_package(tinyxml2 REQUIRED)
# Checks the DDS Security files before Fast DDS's plugins read them (libssl-dev).
find_package(OpenSSL REQUIRED)

# CdrCodec (cdr.h), header-only over the generated types: what common/wire may use of this
# folder without linking a participant's worth of DDS.
add_library(servo_cdr INTERFACE)
target_include_directories(servo_cdr INTERFACE ${SERVO_SOURCE_DIR}/common)
target_link_libraries(servo_cdr INTERFACE servo_idl)

file(GLOB servo_dds_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(servo_dds STATIC ${servo_dds_sources})
target_include_directories(servo_dds PUBLIC ${SERVO_SOURCE_DIR}/common)
target_link_libraries(servo_dds
  PUBLIC servo_cdr servo_idl fastrtps fastcdr spdlog::spdlog Threads::Threads
  PRIVATE tinyxml2::tinyxml2 OpenSSL::Crypto servo_warnings)
# Last resort when neither $SERVO_DDS_PROFILE nor an installed copy exists.
target_compile_definitions(servo_dds PRIVATE
  SERVO_DDS_SOURCE_PROFILE="${SERVO_CONFIG_DIR}/dds/loopback_profile.xml")

install(FILES ${SERVO_CONFIG_DIR}/dds/loopback_profile.xml DESTINATION share/servo/dds)
install(FILES ${SERVO_CONFIG_DIR}/dds/lan_profile.xml DESTINATION share/servo/dds)
install(FILES ${SERVO_CONFIG_DIR}/dds/tools_profile.xml DESTINATION share/servo/dds)
