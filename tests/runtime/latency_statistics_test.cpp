#include <chrono>

#include <gtest/gtest.h>

#include "runtime/latency_statistics.h"

namespace servo::runtime {
namespace {

using std::chrono::microseconds;
using std::chrono::nanoseconds;

TEST(LatencyStatistics, EmptyIsAllZero) {
  const LatencyStatistics stats(16);
  const auto summary = stats.summary();
  EXPECT_EQ(summary.count, 0u);
  EXPECT_EQ(summary.lifetime_count, 0u);
  EXPECT_EQ(summary.max, nanoseconds(0));
}

TEST(LatencyStatistics, OneToHundredMicroseconds) {
  LatencyStatistics stats(1000);
  // Recorded out of order: the summary must not depend on arrival order.
  for (int i = 100; i >= 1; i -= 2) {
    stats.record(microseconds(i));
  }
  for (int i = 1; i <= 99; i += 2) {
    stats.record(microseconds(i));
  }
  const auto summary = stats.summary();
  EXPECT_EQ(summary.count, 100u);
  EXPECT_EQ(summary.min, microseconds(1));
  EXPECT_EQ(summary.median, microseconds(50));  // nearest rank: 50th of 100
  EXPECT_EQ(summary.p99, microseconds(99));
  EXPECT_EQ(summary.max, microseconds(100));
  EXPECT_EQ(summary.lifetime_max, microseconds(100));
}

TEST(LatencyStatistics, OddCountMedianIsTheMiddle) {
  LatencyStatistics stats(8);
  for (int value : {7, 3, 5}) {
    stats.record(nanoseconds(value));
  }
  const auto summary = stats.summary();
  EXPECT_EQ(summary.median, nanoseconds(5));
  EXPECT_EQ(summary.p99, nanoseconds(7));
  EXPECT_EQ(summary.min, nanoseconds(3));
}

TEST(LatencyStatistics, WindowKeepsTheNewestSamples) {
  LatencyStatistics stats(4);
  for (int value : {1000, 1, 2, 3, 4}) {
    stats.record(nanoseconds(value));
  }
  const auto summary = stats.summary();
  EXPECT_EQ(summary.count, 4u);
  EXPECT_EQ(summary.lifetime_count, 5u);
  EXPECT_EQ(summary.max, nanoseconds(4));              // 1000 has left the window...
  EXPECT_EQ(summary.lifetime_max, nanoseconds(1000));  // ...but not the lifetime maximum
  EXPECT_EQ(summary.min, nanoseconds(1));
}

TEST(LatencyStatistics, SummaryLeavesSamplesIntact) {
  LatencyStatistics stats(8);
  for (int value : {9, 1, 8, 2}) {
    stats.record(nanoseconds(value));
  }
  const auto first = stats.summary();
  stats.record(nanoseconds(5));
  const auto second = stats.summary();
  EXPECT_EQ(first.median, nanoseconds(2));
  EXPECT_EQ(second.median, nanoseconds(5));
  EXPECT_EQ(second.max, nanoseconds(9));
}

TEST(LatencyStatistics, ClearForgetsEverything) {
  LatencyStatistics stats(8);
  stats.record(nanoseconds(5));
  stats.clear();
  EXPECT_EQ(stats.summary().count, 0u);
  EXPECT_EQ(stats.summary().lifetime_max, nanoseconds(0));
}

TEST(LatencyStatistics, MicrosecondConversion) {
  EXPECT_DOUBLE_EQ(to_microseconds(nanoseconds(1500)), 1.5);
}

}  // namespace
}  // namespace servo::runtime
