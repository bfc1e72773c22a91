# The CAN drive bridge's rig as a library: its file (bridge or drive file), the bus it opens and
# the CanDriveRig it builds. servo-can-bridge serves it over DDS; servo-node runs it in process.
add_library(servo_can_bridge_rig STATIC can_bridge_rig.cpp)
target_link_libraries(servo_can_bridge_rig PUBLIC servo_can_drive_rig servo_service PRIVATE servo_warnings)
