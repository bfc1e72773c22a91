file(GLOB control_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(control_tests ${control_tests})
target_link_libraries(control_tests PRIVATE servo_experiment servo_allocation_counter GTest::gtest_main
  servo_warnings)
target_compile_definitions(control_tests PRIVATE SERVO_CONFIG_DIR="${SERVO_CONFIG_DIR}")
gtest_discover_tests(control_tests DISCOVERY_TIMEOUT 30)
servo_gtest_labels(control_tests unit)
