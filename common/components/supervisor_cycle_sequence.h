#pragma once
#include <cstdint>

namespace servo::components {

// Which cycles the supervisor steps, so that it steps every cycle once, in
// order, whatever the bus delivers: the supervisor core faults on a broken
// sequence ("cycle gap" when it jumps ahead: the supervisor was frozen or
// fell far behind; "sequence broken" when it goes back: a restarted rig),
// and the service must not make one out of ordinary jitter.
//
// - The next cycle is stepped.
// - A short jump ahead (fewer than `fill_limit` cycles skipped: a sample
//   lost or overwritten in a keep-last queue) first steps the skipped
//   cycles as missing, so the watchdogs count them.
// - A long jump ahead, or a jump back of `fill_limit` cycles or more, is
//   stepped as it came: the core judges it.
// - A sample of a cycle stepped already, within `fill_limit` (it came after
//   the service stepped it as missing), is dropped.
// - Silence (no sample in the service's wait) steps the next cycle as
//   missing.
class SupervisorCycleSequence {
 public:
  struct Plan {
    bool drop = false;               // nothing to step
    std::uint64_t missing_from = 0;  // cycles [missing_from, cycle) step as missing first
    std::uint64_t cycle = 0;         // the cycle the sample is stepped at
  };

  explicit SupervisorCycleSequence(std::uint64_t fill_limit) : fill_limit_(fill_limit) {}

  Plan on_sample(std::uint64_t sample_cycle) const;
  // The cycle to step as missing now; only once a first cycle was stepped.
  std::uint64_t on_silence() const { return last_ + 1; }
  void stepped(std::uint64_t cycle) {
    last_ = cycle;
    started_ = true;
  }
  bool started() const { return started_; }
  std::uint64_t last() const { return last_; }

 private:
  std::uint64_t fill_limit_;
  std::uint64_t last_ = 0;
  bool started_ = false;
};

}  // namespace servo::components
