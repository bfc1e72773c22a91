# One folder a program; each owns its CMakeLists.txt.
foreach(service can_bridge can_drive_sim can_tool controller experiment foxglove launch node
        observer plot recorder rig_sim servoctl supervisor)
  add_subdirectory(${service})
endforeach()

# Every program of the product is installed beside the others: servo-launch
# finds the services in its own directory.
install(TARGETS servo-experiment servo-launch servo-rig-sim servo-observer servo-controller
                servo-supervisor servo-recorder servoctl servo-plot servo-node servo-can-bridge
                servo-can-drive-sim servo-can servo-foxglove
        RUNTIME DESTINATION bin)
