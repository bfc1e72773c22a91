#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace servo::runtime {

// Latency statistics over the last `window` samples, plus lifetime count and
// maximum. All storage is allocated at construction: record() never
// allocates, summary() sorts into a preallocated scratch buffer. Not
// thread-safe: one owner (usually the loop thread) records and summarises.
class LatencyStatistics {
 public:
  struct Summary {
    std::size_t count = 0;        // samples in the window
    uint64_t lifetime_count = 0;  // samples ever recorded
    std::chrono::nanoseconds min{0};
    std::chrono::nanoseconds median{0};
    std::chrono::nanoseconds p99{0};
    std::chrono::nanoseconds p999{0};  // 99.9th percentile
    std::chrono::nanoseconds max{0};
    std::chrono::nanoseconds lifetime_max{0};
  };

  explicit LatencyStatistics(std::size_t window = 10'000);

  void record(std::chrono::nanoseconds latency);
  void clear();

  // Percentiles by nearest rank: the p-quantile is the ceil(p * n)-th
  // smallest sample (so the median of an even count is the lower middle).
  // All zero when nothing was recorded.
  Summary summary() const;

  std::size_t window() const { return samples_.size(); }

 private:
  std::vector<int64_t> samples_;
  mutable std::vector<int64_t> scratch_;
  std::size_t next_ = 0;
  std::size_t count_ = 0;
  uint64_t lifetime_count_ = 0;
  int64_t lifetime_max_ = 0;
};

// Microseconds as a double, the unit of SupervisorStatus latency fields.
inline double to_microseconds(std::chrono::nanoseconds value) {
  return static_cast<double>(value.count()) * 1e-3;
}

}  // namespace servo::runtime
