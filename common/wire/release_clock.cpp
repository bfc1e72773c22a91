#include "wire/release_clock.h"

namespace servo::wire {

ReleaseClock::ReleaseClock(std::size_t window)
    : queue_(window > 0 ? window : 1), window_(window > 0 ? window : 1) {}

Stamp ReleaseClock::stamp(std::uint64_t sample_time_ns) noexcept {
  return stamp_at(sample_time_ns, wall_clock_now_ns());
}

Stamp ReleaseClock::stamp_at(std::uint64_t sample_time_ns, std::uint64_t wall_now_ns) noexcept {
  // Once a cycle: its first sample, the one taken nearest its release.
  if (!any_ || sample_time_ns != last_sample_time_) {
    any_ = true;
    last_sample_time_ = sample_time_ns;
    const std::uint64_t cycle = cycles_++;
    const Offset offset{cycle, static_cast<std::int64_t>(wall_now_ns - sample_time_ns)};
    const std::size_t capacity = queue_.size();
    // Offsets no less than this one can never be the least again: drop them from the back.
    while (size_ > 0 && queue_[(head_ + size_ - 1) % capacity].ns >= offset.ns) --size_;
    // Those older than the window from the front.
    while (size_ > 0 && queue_[head_].cycle + window_ <= cycle) {
      head_ = (head_ + 1) % capacity;
      --size_;
    }
    queue_[(head_ + size_) % capacity] = offset;
    ++size_;
  }
  const std::int64_t least = queue_[head_].ns;
  const std::int64_t log = static_cast<std::int64_t>(sample_time_ns) + least;
  return {log > 0 ? static_cast<std::uint64_t>(log) : 0, wall_now_ns};
}

}  // namespace servo::wire
