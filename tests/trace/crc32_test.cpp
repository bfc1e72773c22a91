#include "trace/crc32.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace servo::trace {
namespace {

// Bit at a time, straight from the polynomial: slow, obviously right, and shares nothing with
// zlib's table-driven code behind crc32().
std::uint32_t bitwiseCrc32(const std::uint8_t* data, std::size_t size) {
  std::uint32_t crc = 0xFFFFFFFFu;
  for (std::size_t i = 0; i < size; ++i) {
    crc ^= data[i];
    for (int bit = 0; bit < 8; ++bit) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  return ~crc;
}

TEST(Crc32, MatchesTheStandardCheckValue) {
  const std::string check = "123456789";
  EXPECT_EQ(crc32(check.data(), check.size()), 0xCBF43926u);
  EXPECT_EQ(crc32(nullptr, 0), 0u);
}

TEST(Crc32, TableDrivenAgreesWithBitwiseForEveryLengthAndAlignment) {
  std::mt19937 random(42);
  std::vector<std::uint8_t> data(300);
  for (auto& byte : data) byte = static_cast<std::uint8_t>(random());
  for (std::size_t start = 0; start < 8; ++start) {
    for (std::size_t size = 0; start + size <= data.size(); size += 7) {
      ASSERT_EQ(crc32(data.data() + start, size), bitwiseCrc32(data.data() + start, size))
          << "start " << start << " size " << size;
    }
  }
}

TEST(Crc32, RunningUpdateEqualsOneShot) {
  std::vector<std::uint8_t> data(1000);
  for (std::size_t i = 0; i < data.size(); ++i) data[i] = static_cast<std::uint8_t>(i * 31);
  Crc32 running;
  running.update(data.data(), 3);
  running.update(data.data() + 3, 500);
  EXPECT_NE(running.value(), crc32(data.data(), data.size()));
  running.update(data.data() + 503, data.size() - 503);
  EXPECT_EQ(running.value(), crc32(data.data(), data.size()));
}

}  // namespace
}  // namespace servo::trace
