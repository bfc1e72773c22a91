// A SampleClock for real-time traces written where the release time itself is not at hand.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "wire/trace_session.h"

namespace servo::wire {

// The wall clock at each cycle's release, for a thread behind the real-time loop (servo-node's
// publisher) that has the sample's time but not the release: cycle k's sample time is k periods,
// the loop's schedule from cycle 0's release (runtime::PeriodicLoop releases at absolute times).
// Each cycle's offset, wall clock when its first sample is stamped - its sample time, is its
// release on the wall clock plus how late the thread got to it; the least offset over the last
// `window` cycles is the release seen with the least lateness. Log time = sample time + that
// offset, so a cycle the thread took late is still stamped at its release, and the cycles of a
// run keep the loop's spacing. The window lets the estimate follow releases the loop skipped
// after an overrun (the sample time then falls behind the wall clock by the periods skipped), a
// window later; until then those cycles are stamped up to the skipped periods early. Publish
// time = the wall clock when the sample is stamped (the thread publishes it then).
// No allocation, no locks, one clock_gettime a sample (vDSO).
class ReleaseClock : public SampleClock {
 public:
  explicit ReleaseClock(std::size_t window = 1000);
  Stamp stamp(std::uint64_t sample_time_ns) noexcept override;
  // The same, with the wall clock given (tests).
  Stamp stamp_at(std::uint64_t sample_time_ns, std::uint64_t wall_now_ns) noexcept;

 private:
  struct Offset {
    std::uint64_t cycle;  // counts the distinct sample times seen
    std::int64_t ns;
  };
  // Monotonic queue of the window's offsets, increasing: front is the least.
  std::vector<Offset> queue_;
  std::size_t head_ = 0, size_ = 0;
  std::size_t window_;
  std::uint64_t cycles_ = 0;
  std::uint64_t last_sample_time_ = 0;
  bool any_ = false;
};

}  // namespace servo::wire
