# DDS foundation tests. Each test uses its own DDS domain (noted beside it,
# 100-139 here) so ctest -j runs never cross-talk.
add_executable(servo-dds-test-peer dds_test_peer.cpp)
target_link_libraries(servo-dds-test-peer PRIVATE servo_dds servo_runtime CLI11::CLI11 servo_warnings)

add_executable(servo_dds_tests
  profile_test.cpp
  exchange_test.cpp
  locality_test.cpp
  cdr_test.cpp
  schema_text_test.cpp
  cross_process_test.cpp)
target_link_libraries(servo_dds_tests PRIVATE servo_dds GTest::gtest_main servo_warnings)
target_compile_definitions(servo_dds_tests PRIVATE
  SERVO_TEST_PROFILE="${SERVO_CONFIG_DIR}/dds/loopback_profile.xml"
  SERVO_TOOLS_PROFILE="${SERVO_CONFIG_DIR}/dds/tools_profile.xml"
  SERVO_TEST_PEER="$<TARGET_FILE:servo-dds-test-peer>")
add_dependencies(servo_dds_tests servo-dds-test-peer)
gtest_discover_tests(servo_dds_tests PROPERTIES TIMEOUT 60)
servo_gtest_labels(servo_dds_tests process dds)
