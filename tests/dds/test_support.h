#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include "dds/participant.h"

namespace servo::dds::testing {

// Each test owns one DDS domain so parallel ctest processes never talk to
// each other. tests/dds uses 100-139; the numbers are written next to each test.
inline ParticipantOptions options_for(uint32_t domain_id, const std::string& name) {
  ParticipantOptions options;
  options.name = name;
  options.domain_id = domain_id;
  options.profile_file = SERVO_TEST_PROFILE;
  return options;
}

inline constexpr auto kDiscoveryTimeout = std::chrono::seconds(10);

// This process's scratch directory, removed when the process exits.
inline const std::filesystem::path& temp_dir() {
  struct ScratchDirectory {
    std::filesystem::path path =
        std::filesystem::temp_directory_path() / ("servo_dds_test_" + std::to_string(::getpid()));
    ScratchDirectory() { std::filesystem::create_directories(path); }
    ~ScratchDirectory() {
      std::error_code ignored;
      std::filesystem::remove_all(path, ignored);
    }
  };
  static const ScratchDirectory directory;
  return directory.path;
}

// A file in temp_dir(), for profile files and logs made by a test.
inline std::string write_temp_file(const std::string& name, const std::string& text) {
  const auto path = temp_dir() / name;
  std::ofstream(path) << text;
  return path.string();
}

}  // namespace servo::dds::testing
