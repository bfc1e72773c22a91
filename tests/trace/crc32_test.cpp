#include "trace/crc32.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "mcap_test_reader.h"

namespace servo::trace {
namespace {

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
      ASSERT_EQ(crc32(data.data() + start, size), testing::bitwiseCrc32(data.data() + start, size))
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
