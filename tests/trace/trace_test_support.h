// Helpers shared by the trace tests: a scratch directory and deterministic sample payloads.
#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "../support/temp_dir.h"

namespace servo::trace::testing {

using test_support::TempDir;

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
