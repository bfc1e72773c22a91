add_executable(servo-node main.cpp node_configuration.cpp node_run.cpp node_publisher.cpp node_trace.cpp)
target_include_directories(servo-node PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(servo-node PRIVATE servo_service servo_wire servo_components servo_can_bridge_rig servo_warnings)
target_compile_definitions(servo-node PRIVATE SERVO_VERSION="${PROJECT_VERSION}")
