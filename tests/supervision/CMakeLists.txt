# The supervisor core: state machine, limits, watchdogs, switching, and
# equivalence with the in-process limiter.
file(GLOB supervision_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(supervision_tests ${supervision_tests})
target_link_libraries(supervision_tests PRIVATE servo_supervision servo_allocation_counter GTest::gtest_main
  servo_warnings)
gtest_discover_tests(supervision_tests DISCOVERY_TIMEOUT 30)
servo_gtest_labels(supervision_tests unit)
