#include "runtime/latency_statistics.h"

#include <algorithm>
#include <stdexcept>

namespace servo::runtime {

LatencyStatistics::LatencyStatistics(std::size_t window) : samples_(window), scratch_(window) {
  if (window == 0) {
    throw std::invalid_argument("LatencyStatistics window must hold at least one sample");
  }
}

void LatencyStatistics::record(std::chrono::nanoseconds latency) {
  const int64_t value = latency.count();
  samples_[next_] = value;
  next_ = (next_ + 1) % samples_.size();
  count_ = std::min(count_ + 1, samples_.size());
  if (lifetime_count_ == 0 || value > lifetime_max_) {
    lifetime_max_ = value;
  }
  ++lifetime_count_;
}

void LatencyStatistics::clear() {
  next_ = 0;
  count_ = 0;
  lifetime_count_ = 0;
  lifetime_max_ = 0;
}

LatencyStatistics::Summary LatencyStatistics::summary() const {
  Summary result;
  result.count = count_;
  result.lifetime_count = lifetime_count_;
  result.lifetime_max = std::chrono::nanoseconds(lifetime_max_);
  if (count_ == 0) {
    return result;
  }
  // Until the ring wraps, the samples are the first count_ slots.
  const auto begin = scratch_.begin();
  const auto end = begin + static_cast<std::ptrdiff_t>(count_);
  std::copy(samples_.begin(), samples_.begin() + static_cast<std::ptrdiff_t>(count_), begin);
  // Integer arithmetic (quantile in 1/10000) keeps the rank exact.
  const auto nearest_rank = [&](std::size_t quantile_permyriad) {
    const std::size_t rank = (quantile_permyriad * count_ + 9'999) / 10'000;
    const auto index = static_cast<std::ptrdiff_t>(std::clamp<std::size_t>(rank, 1, count_) - 1);
    std::nth_element(begin, begin + index, end);
    return std::chrono::nanoseconds(*(begin + index));
  };
  result.median = nearest_rank(5'000);
  result.p99 = nearest_rank(9'900);
  result.p999 = nearest_rank(9'990);
  result.min = std::chrono::nanoseconds(*std::min_element(begin, end));
  result.max = std::chrono::nanoseconds(*std::max_element(begin, end));
  return result;
}

}  // namespace servo::runtime
