#include "runtime/periodic_loop.h"

#include <time.h>

#include <cerrno>
#include <stdexcept>

namespace servo::runtime {

PeriodicLoop::PeriodicLoop(const Options& options)
    : period_(options.period),
      wakeup_latency_(options.statistics_window),
      completion_latency_(options.statistics_window) {
  if (period_.count() <= 0) {
    throw std::invalid_argument("PeriodicLoop period must be positive");
  }
}

bool PeriodicLoop::sleep_until(std::chrono::nanoseconds release, const std::atomic<bool>& stop) {
  const timespec when = to_timespec(release);
  for (;;) {
    const int error = clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &when, nullptr);
    if (error == 0) {
      return true;
    }
    if (error != EINTR || stop.load(std::memory_order_relaxed)) {
      return error != EINTR;
    }
  }
}

std::chrono::nanoseconds PeriodicLoop::finish_cycle(std::chrono::nanoseconds release) {
  const std::chrono::nanoseconds finished = monotonic_now();
  completion_latency_.record(finished - release);
  ++cycles_;
  std::chrono::nanoseconds next = release + period_;
  if (finished > next) {
    ++deadline_misses_;
    // Releases at next, next + period, ... up to finished are already past.
    const int64_t passed = (finished - next) / period_ + 1;
    skipped_releases_ += static_cast<uint64_t>(passed);
    next += passed * period_;
  }
  return next;
}

}  // namespace servo::runtime
