# The CAN layer, CANopen and CiA 402, the simulated drive and the CAN drive rig.
file(GLOB can_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(can_tests ${can_tests})
target_link_libraries(can_tests PRIVATE servo_can_drive_rig servo_can_drive_sim_loop servo_experiment
                      GTest::gtest_main servo_warnings)
target_compile_definitions(can_tests PRIVATE SERVO_CONFIG_DIR="${SERVO_CONFIG_DIR}")
gtest_discover_tests(can_tests DISCOVERY_TIMEOUT 30 PROPERTIES LABELS can)
