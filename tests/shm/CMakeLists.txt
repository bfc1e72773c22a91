# Shared-memory hygiene: stale Fast DDS segments of killed processes are
# found and removed, live ones never (DDS domains 230 and 232).
add_executable(shm_cleanup_tests shm_cleanup_test.cpp)
target_link_libraries(shm_cleanup_tests PRIVATE servo_dds GTest::gtest_main servo_warnings)
gtest_discover_tests(shm_cleanup_tests DISCOVERY_TIMEOUT 30)
servo_gtest_labels(shm_cleanup_tests unit shm)

add_test(NAME shm.killed_participant_segments_are_cleaned
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/killed_participant.sh 230 232)
set_tests_properties(shm.killed_participant_segments_are_cleaned PROPERTIES
  ENVIRONMENT "SERVO_TEST_PEER=$<TARGET_FILE:servo-dds-test-peer>;SERVO_TEST_PROFILE=${SERVO_CONFIG_DIR}/dds/loopback_profile.xml"
  TIMEOUT 60 LABELS "shm;process"
  # Alone: a test starting servo-launch beside it cleans the victim's stale
  # files first (seen in CI: its port gone before the leftover check).
  RUN_SERIAL TRUE)
