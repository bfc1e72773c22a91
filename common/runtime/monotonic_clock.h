#pragma once

#include <time.h>

#include <chrono>
#include <cstdint>

namespace servo::runtime {

// CLOCK_MONOTONIC, the clock every periodic wait in the project sleeps on,
// as nanoseconds since its (arbitrary) epoch.
inline std::chrono::nanoseconds monotonic_now() {
  timespec now{};
  clock_gettime(CLOCK_MONOTONIC, &now);
  return std::chrono::seconds(now.tv_sec) + std::chrono::nanoseconds(now.tv_nsec);
}

inline timespec to_timespec(std::chrono::nanoseconds time) {
  const int64_t ns = time.count();
  return timespec{static_cast<time_t>(ns / 1'000'000'000), static_cast<long>(ns % 1'000'000'000)};
}

}  // namespace servo::runtime
