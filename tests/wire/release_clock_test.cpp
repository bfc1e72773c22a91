// ReleaseClock: the wall clock at a cycle's release, from the sample time and when a thread
// behind the loop got to the cycle.
#include <gtest/gtest.h>

#include <cstdint>

#include "wire/release_clock.h"

namespace servo::wire {
namespace {

constexpr std::uint64_t kPeriod = 1'000'000;                     // 1 ms
constexpr std::uint64_t kRelease0 = 1'700'000'000'000'000'000u;  // cycle 0's, on the wall clock

std::uint64_t sample_time(std::uint64_t k) { return k * kPeriod; }

TEST(ReleaseClock, StampsEachCycleAtItsReleaseWithTheLeastLatenessSeen) {
  ReleaseClock clock(100);
  // Cycle 0 taken 200 us late, cycle 1 20 us late, the rest 100 us late.
  const Stamp s0 = clock.stamp_at(sample_time(0), kRelease0 + 200'000);
  EXPECT_EQ(s0.log_time_ns, kRelease0 + 200'000);
  EXPECT_EQ(s0.publish_time_ns, kRelease0 + 200'000);
  const Stamp s1 = clock.stamp_at(sample_time(1), kRelease0 + kPeriod + 20'000);
  EXPECT_EQ(s1.log_time_ns, kRelease0 + kPeriod + 20'000);
  for (std::uint64_t k = 2; k < 50; ++k) {
    const std::uint64_t now = kRelease0 + sample_time(k) + 100'000;
    const Stamp s = clock.stamp_at(sample_time(k), now);
    EXPECT_EQ(s.log_time_ns, kRelease0 + sample_time(k) + 20'000) << k;
    EXPECT_EQ(s.publish_time_ns, now);
    // The cycle's other samples, a little later: the same log time, their own publish time.
    const Stamp t = clock.stamp_at(sample_time(k), now + 30'000);
    EXPECT_EQ(t.log_time_ns, s.log_time_ns) << k;
    EXPECT_EQ(t.publish_time_ns, now + 30'000);
  }
}

TEST(ReleaseClock, AStallDoesNotMoveTheReleases) {
  ReleaseClock clock(1000);
  for (std::uint64_t k = 0; k < 100; ++k)
    clock.stamp_at(sample_time(k), kRelease0 + sample_time(k) + 50'000);
  // Cycles 100..399 all taken at once, 0.4 s after cycle 100's release.
  const std::uint64_t burst = kRelease0 + sample_time(100) + 400'000'000;
  for (std::uint64_t k = 100; k < 400; ++k) {
    const Stamp s = clock.stamp_at(sample_time(k), burst + (k - 100) * 1000);
    EXPECT_EQ(s.log_time_ns, kRelease0 + sample_time(k) + 50'000) << k;
    EXPECT_LE(s.log_time_ns, s.publish_time_ns);
  }
}

TEST(ReleaseClock, FollowsSkippedReleasesAWindowLater) {
  constexpr std::uint64_t kWindow = 50;
  ReleaseClock clock(kWindow);
  for (std::uint64_t k = 0; k < 100; ++k)
    clock.stamp_at(sample_time(k), kRelease0 + sample_time(k) + 10'000);
  // An overrun at cycle 100: three releases skipped, cycle k now released at k + 3 periods.
  auto release = [](std::uint64_t k) { return kRelease0 + sample_time(k + 3); };
  for (std::uint64_t k = 100; k < 300; ++k) {
    const Stamp s = clock.stamp_at(sample_time(k), release(k) + 10'000);
    if (k < 100 + kWindow - 1) {
      EXPECT_EQ(s.log_time_ns, release(k) + 10'000 - 3 * kPeriod) << k;  // not yet
    } else {
      EXPECT_EQ(s.log_time_ns, release(k) + 10'000) << k;
    }
  }
}

}  // namespace
}  // namespace servo::wire
