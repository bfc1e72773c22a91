#pragma once

#include <atomic>
#include <chrono>
#include <cstddef>
#include <cstdint>

#include "runtime/latency_statistics.h"
#include "runtime/monotonic_clock.h"

namespace servo::runtime {

// What a step is told about its cycle; times are monotonic_now() values.
struct CycleTiming {
  uint64_t cycle = 0;                   // 0 for the first step
  std::chrono::nanoseconds release{0};  // when the step was due
  std::chrono::nanoseconds wakeup{0};   // when the thread actually woke
};

// Runs a step once a period, releases at absolute times start + k * period on
// CLOCK_MONOTONIC (clock_nanosleep TIMER_ABSTIME, so lateness never
// accumulates). A step that finishes after the next release is a deadline
// miss; the releases already past are then skipped, keeping the phase.
// Statistics: release->wakeup and release->step end. Nothing allocates per cycle.
class PeriodicLoop {
 public:
  struct Options {
    std::chrono::nanoseconds period{std::chrono::milliseconds(1)};
    std::size_t statistics_window = 10'000;
  };

  explicit PeriodicLoop(const Options& options);

  // Calls step(const CycleTiming&) -> bool each period until it returns false
  // or stop becomes true (checked before every wait, and when a signal
  // interrupts the sleep). The first release is one period after the call.
  template <class Step>
  void run(const std::atomic<bool>& stop, Step&& step) {
    std::chrono::nanoseconds release = monotonic_now() + period_;
    while (!stop.load(std::memory_order_relaxed)) {
      if (!sleep_until(release, stop)) {
        break;
      }
      const CycleTiming timing{cycles_, release, monotonic_now()};
      wakeup_latency_.record(timing.wakeup - release);
      const bool keep_going = step(timing);
      release = finish_cycle(release);
      if (!keep_going) {
        break;
      }
    }
  }

  std::chrono::nanoseconds period() const { return period_; }
  uint64_t cycles() const { return cycles_; }
  uint64_t deadline_misses() const { return deadline_misses_; }
  uint64_t skipped_releases() const { return skipped_releases_; }
  const LatencyStatistics& wakeup_latency() const { return wakeup_latency_; }
  const LatencyStatistics& completion_latency() const { return completion_latency_; }

 private:
  // False when stop was requested while sleeping.
  static bool sleep_until(std::chrono::nanoseconds release, const std::atomic<bool>& stop);
  // Records the finished step and returns the next release.
  std::chrono::nanoseconds finish_cycle(std::chrono::nanoseconds release);

  std::chrono::nanoseconds period_;
  uint64_t cycles_ = 0;
  uint64_t deadline_misses_ = 0;
  uint64_t skipped_releases_ = 0;
  LatencyStatistics wakeup_latency_;
  LatencyStatistics completion_latency_;
};

}  // namespace servo::runtime
