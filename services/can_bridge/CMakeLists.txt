add_library(servo_can_bridge_rig STATIC can_bridge_rig.cpp)
target_include_directories(servo_can_bridge_rig PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(servo_can_bridge_rig PUBLIC servo_can_drive_rig servo_service PRIVATE servo_warnings)

# The program needs run_rig_service (common/service/rig_service.cpp).
if(EXISTS ${SERVO_SOURCE_DIR}/common/service/rig_service.cpp)
  add_executable(servo-can-bridge main.cpp)
  target_link_libraries(servo-can-bridge PRIVATE servo_can_bridge_rig servo_bridge servo_warnings)
endif()
