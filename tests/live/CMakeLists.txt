# servo-foxglove: its pure parts (common/live) as unit tests, and the server itself checked by
# Foxglove's own client library (npm) against a lockstep run.
add_executable(servo_live_tests client_queue_test.cpp foxglove_protocol_test.cpp
               live_sink_test.cpp)
target_link_libraries(servo_live_tests
  PRIVATE servo_live servo_bridge nlohmann_json::nlohmann_json GTest::gtest_main servo_warnings)
# One ctest for the binary: gtest_discover_tests (CMake 3.25) cannot give its tests two labels.
add_test(NAME live.unit_tests COMMAND servo_live_tests)
set_tests_properties(live.unit_tests PROPERTIES TIMEOUT 60 LABELS "unit;live")
