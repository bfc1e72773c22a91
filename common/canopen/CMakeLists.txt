# The CANopen master subset and CiA 402 (NMT, SDO, PDO, SYNC, heartbeat,
# EMCY, the drive state machine), pure over can::Frame; the simulated drive;
# and the CAN drive rig of common/components built on them.
file(GLOB servo_canopen_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(servo_canopen STATIC ${servo_canopen_sources})
target_include_directories(servo_canopen PUBLIC ${SERVO_SOURCE_DIR}/common)
target_link_libraries(servo_canopen PUBLIC servo_can servo_control servo_config PRIVATE servo_warnings)

# The CAN drive rig (common/components/can_drive_rig.cpp): servo_components
# compiles every source of its folder, so it links this layer; without that
# library the rig is built on its own.
if(TARGET servo_components)
  target_link_libraries(servo_components PUBLIC servo_canopen)
  add_library(servo_can_drive_rig INTERFACE)
  target_link_libraries(servo_can_drive_rig INTERFACE servo_components)
else()
  add_library(servo_can_drive_rig STATIC ${SERVO_SOURCE_DIR}/common/components/can_drive_rig.cpp)
  target_include_directories(servo_can_drive_rig PUBLIC ${SERVO_SOURCE_DIR}/common)
  target_link_libraries(servo_can_drive_rig PUBLIC servo_canopen PRIVATE servo_warnings)
endif()
