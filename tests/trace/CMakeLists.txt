# Unit tests of the MCAP trace writer, read back with an independent test reader.
find_package(PkgConfig REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
pkg_check_modules(LZ4 REQUIRED IMPORTED_TARGET liblz4)

add_library(servo_trace_test_reader STATIC mcap_test_reader.cpp)
target_include_directories(servo_trace_test_reader PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(servo_trace_test_reader PRIVATE PkgConfig::ZSTD PkgConfig::LZ4 servo_warnings)

add_executable(servo_trace_tests
  crc32_test.cpp
  mcap_writer_test.cpp
  trace_recorder_test.cpp
)
target_link_libraries(servo_trace_tests
  PRIVATE servo_trace servo_trace_test_reader GTest::gtest_main servo_warnings)
gtest_discover_tests(servo_trace_tests DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 120)
