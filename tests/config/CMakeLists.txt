# docs/configuration.md against the code: every key the loaders ask for, when they read every
# shipped file, is on the page, and the page names no other.
add_executable(config_tests configuration_reference_test.cpp)
target_link_libraries(config_tests PRIVATE servo_service servo_can_bridge_rig GTest::gtest_main
  servo_warnings)
target_include_directories(config_tests PRIVATE ${SERVO_SOURCE_DIR}/services/can_bridge)
target_compile_definitions(config_tests PRIVATE SERVO_SOURCE_DIR="${SERVO_SOURCE_DIR}")
gtest_discover_tests(config_tests DISCOVERY_TIMEOUT 30)
servo_gtest_labels(config_tests unit)
