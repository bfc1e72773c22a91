#include <atomic>
#include <chrono>
#include <thread>

#include <gtest/gtest.h>

#include "runtime/periodic_loop.h"

namespace servo::runtime {
namespace {

using namespace std::chrono_literals;

PeriodicLoop::Options every(std::chrono::nanoseconds period) {
  PeriodicLoop::Options options;
  options.period = period;
  options.statistics_window = 256;
  return options;
}

TEST(PeriodicLoop, StepOverrunningThePeriodIsADeadlineMiss) {
  PeriodicLoop loop(every(2ms));
  std::atomic<bool> stop{false};
  constexpr uint64_t kCycles = 12;
  uint64_t overruns = 0;
  loop.run(stop, [&](const CycleTiming& timing) {
    // Every third step sleeps past two periods: it must end after the next release.
    if (timing.cycle % 3 == 0) {
      ++overruns;
      std::this_thread::sleep_for(5ms);
    }
    return timing.cycle + 1 < kCycles;
  });
  EXPECT_EQ(loop.cycles(), kCycles);
  EXPECT_EQ(overruns, 4u);
  // A loaded machine may add misses, never remove the deliberate ones.
  EXPECT_GE(loop.deadline_misses(), overruns);
  EXPECT_LE(loop.deadline_misses(), kCycles);
  // Each 5 ms overrun of a 2 ms period passes at least two releases.
  EXPECT_GE(loop.skipped_releases(), 2 * overruns);
}

TEST(PeriodicLoop, EveryStepOverrunningMissesEveryDeadline) {
  PeriodicLoop loop(every(1ms));
  std::atomic<bool> stop{false};
  loop.run(stop, [&](const CycleTiming& timing) {
    std::this_thread::sleep_for(3ms);
    return timing.cycle + 1 < 5;
  });
  EXPECT_EQ(loop.cycles(), 5u);
  EXPECT_EQ(loop.deadline_misses(), 5u);
}

TEST(PeriodicLoop, ReleasesAreAbsoluteAndOnePeriodApart) {
  PeriodicLoop loop(every(3ms));
  std::atomic<bool> stop{false};
  std::chrono::nanoseconds first{0};
  std::chrono::nanoseconds last{0};
  loop.run(stop, [&](const CycleTiming& timing) {
    if (timing.cycle == 0) {
      first = timing.release;
    }
    last = timing.release;
    EXPECT_GE(timing.wakeup, timing.release);  // never woken early
    return timing.cycle + 1 < 10;
  });
  // Without overruns the k-th release is exactly first + k * period.
  if (loop.deadline_misses() == 0) {
    EXPECT_EQ(last - first, 9 * 3ms);
  }
  EXPECT_EQ((last - first) % 3ms, 0ns);
}

TEST(PeriodicLoop, RecordsLatencyEveryCycle) {
  PeriodicLoop loop(every(1ms));
  std::atomic<bool> stop{false};
  loop.run(stop, [&](const CycleTiming& timing) { return timing.cycle + 1 < 20; });
  const auto wakeup = loop.wakeup_latency().summary();
  const auto completion = loop.completion_latency().summary();
  EXPECT_EQ(wakeup.count, 20u);
  EXPECT_EQ(completion.count, 20u);
  EXPECT_GE(wakeup.min, 0ns);
  EXPECT_GE(completion.min, wakeup.min);
  EXPECT_LE(wakeup.min, wakeup.median);
  EXPECT_LE(wakeup.median, wakeup.p99);
  EXPECT_LE(wakeup.p99, wakeup.max);
}

TEST(PeriodicLoop, StopFlagEndsTheLoop) {
  PeriodicLoop loop(every(1ms));
  std::atomic<bool> stop{false};
  loop.run(stop, [&](const CycleTiming& timing) {
    if (timing.cycle == 4) {
      stop = true;
    }
    return true;
  });
  EXPECT_EQ(loop.cycles(), 5u);
}

TEST(PeriodicLoop, StopBeforeRunRunsNothing) {
  PeriodicLoop loop(every(1ms));
  std::atomic<bool> stop{true};
  loop.run(stop, [&](const CycleTiming&) { return true; });
  EXPECT_EQ(loop.cycles(), 0u);
}

TEST(PeriodicLoop, RejectsNonPositivePeriod) {
  EXPECT_THROW(PeriodicLoop(every(0ns)), std::invalid_argument);
}

}  // namespace
}  // namespace servo::runtime
