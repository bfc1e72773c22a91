# The components each service runs a cycle with, alone and composed as
# servo-node composes them: cycle inputs in, outputs checked, no DDS.
file(GLOB component_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(component_tests ${component_tests})
target_link_libraries(component_tests PRIVATE servo_components servo_service servo_experiment
  servo_allocation_counter GTest::gtest_main servo_warnings)
target_compile_definitions(component_tests PRIVATE SERVO_CONFIG_DIR="${SERVO_CONFIG_DIR}")
# The CAN drive bridge's cases of the node cycle: the bridge's rig and the
# simulated drive it starts.
target_link_libraries(component_tests PRIVATE servo_can_bridge_rig)
add_dependencies(component_tests servo-can-drive-sim)
gtest_discover_tests(component_tests DISCOVERY_TIMEOUT 30)
# The two CAN cases start the simulated drive as a process.
servo_gtest_labels(component_tests unit components
                   PROCESS "^(NodeCycle\\.AWholeCycleOverTheCanBridge|NodeControlledStop\\.OnACanDrive)")
# Those CAN cases carry label can too: set once the discovered tests exist
# (gtest_discover_tests passes one label only).
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES
             ${CMAKE_CURRENT_SOURCE_DIR}/can_labels.cmake)
