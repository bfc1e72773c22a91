// Helpers shared by the trace tests: a scratch directory and deterministic sample payloads.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace servo::trace::testing {

// A fresh directory under TMPDIR, removed with everything in it on destruction.
class TempDir {
 public:
  TempDir() {
    const char* base = std::getenv("TMPDIR");
    std::string pattern = std::string(base != nullptr ? base : "/tmp") + "/servo-trace-XXXXXX";
    if (::mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
    path_ = pattern;
  }
  ~TempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

inline constexpr char kSampleIdl[] =
    "module servo {\n"
    "  @final struct Sample {\n"
    "    unsigned long long cycle;\n"
    "    double time;\n"
    "    double value;\n"
    "  };\n"
    "};\n";

// XCDR1 little-endian servo::Sample: encapsulation header 00 01 00 00, then three 8-byte fields,
// padded with `extra` filler bytes so tests can choose a payload size. The bytes depend on cycle
// only, so a test can rebuild and compare them.
inline std::vector<std::uint8_t> makeSamplePayload(std::uint64_t cycle, std::size_t extra = 0) {
  std::vector<std::uint8_t> bytes = {0x00, 0x01, 0x00, 0x00};
  auto put = [&bytes](std::uint64_t bits) {
    for (int byte = 0; byte < 8; ++byte)
      bytes.push_back(static_cast<std::uint8_t>(bits >> (8 * byte)));
  };
  auto bitsOf = [](double value) {
    std::uint64_t bits;
    std::memcpy(&bits, &value, sizeof(bits));
    return bits;
  };
  put(cycle);
  put(bitsOf(static_cast<double>(cycle) * 0.001));
  put(bitsOf(static_cast<double>(cycle) * 0.5 - 100.0));
  for (std::size_t i = 0; i < extra; ++i) bytes.push_back(static_cast<std::uint8_t>(cycle + i));
  return bytes;
}

}  // namespace servo::trace::testing
