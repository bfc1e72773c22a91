# servo_wire: conversions, wire CDR, TraceSession and the experiment recording; and the MCAP
# reader of common/trace (Foxglove's reader checks the same files in tests/mcap_node).
file(GLOB wire_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(servo_wire_tests ${wire_tests})
target_include_directories(servo_wire_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(servo_wire_tests
  PRIVATE servo_wire servo_mcap_reader servo_allocation_counter
          GTest::gtest_main servo_warnings)
target_compile_definitions(servo_wire_tests PRIVATE
  SERVO_CONFIG_DIR="${SERVO_CONFIG_DIR}" SERVO_SOURCE_DIR="${SERVO_SOURCE_DIR}")
gtest_discover_tests(servo_wire_tests DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 60)
servo_gtest_labels(servo_wire_tests unit)
