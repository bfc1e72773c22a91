# MCAP trace writing: record format, compression and the recorder (its real-time queue is
# runtime::SpscRing, a header of servo_runtime).
find_package(PkgConfig REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
pkg_check_modules(LZ4 REQUIRED IMPORTED_TARGET liblz4)
# MCAP's CRC-32 is zlib's.
find_package(ZLIB REQUIRED)

add_library(servo_trace STATIC
  chunk_compressor.cpp
  crc32.cpp
  mcap_records.cpp
  mcap_writer.cpp
  trace_recorder.cpp
)
target_include_directories(servo_trace PUBLIC ${SERVO_SOURCE_DIR}/common)
target_link_libraries(servo_trace
  PUBLIC servo_runtime Threads::Threads
  PRIVATE PkgConfig::ZSTD PkgConfig::LZ4 ZLIB::ZLIB spdlog::spdlog servo_warnings)

# Reading traces back (servo-plot, tests).
add_library(servo_mcap_reader STATIC mcap_reader.cpp)
target_include_directories(servo_mcap_reader PUBLIC ${SERVO_SOURCE_DIR}/common)
target_link_libraries(servo_mcap_reader
  PUBLIC servo_trace
  PRIVATE PkgConfig::ZSTD PkgConfig::LZ4 servo_warnings)
