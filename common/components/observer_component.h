#pragma once
#include "components/cycle_samples.h"
#include "control/feso.h"
#include "control/rig_simulator.h"

namespace servo::components {

// servo-observer's cycle: the FESO (eq. 8) on every rig sample. The first
// sample, or one after a gap longer than gap_reset_periods, starts the
// estimate afresh at the measured position instead of integrating across
// the gap; a shorter gap is integrated over its length.
class ObserverComponent {
 public:
  ObserverComponent(const FesoParameters& p, double period, long gap_reset_periods);

  EstimateSample step(const RigSample& sample);
  // The estimate after the last step (cycle 0's before any step).
  const EstimateSample& last() const { return last_; }
  // Resets since the start, the first one included.
  unsigned long resets() const { return resets_; }
  // Cycles missing before the last reset (0 when it was the first sample).
  std::uint64_t last_gap() const { return last_gap_; }

 private:
  Feso feso_;
  double period_;
  std::uint64_t gap_reset_periods_;
  bool started_ = false;
  std::uint64_t last_cycle_ = 0;
  unsigned long resets_ = 0;
  std::uint64_t last_gap_ = 0;
  EstimateSample last_;
};

}  // namespace servo::components
