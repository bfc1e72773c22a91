#pragma once
#include "control/feso.h"

namespace servo {

// The FESO as the controllers see it: updated on every RigState, it hands
// the controller of cycle k the compensation current u_c = -z5/b0 (eq. 20)
// of this cycle (compensation_delay_cycles 0) or of the last one (1, the
// services' timing: the observer beside the controllers, off the critical
// path). With update = kNewestMeasurement and delay 0 the current applied at
// cycle k depends on y(k); with the defaults it depends on y(k-2) at the
// newest.
class FesoCompensation {
 public:
  explicit FesoCompensation(const FesoParameters& p) : feso_(p) {}

  void reset(double position) { feso_.reset(position); }
  // RigState(k): the measured position and the current applied during the
  // last cycle; `update` is false for the sample the observer was reset on.
  // Returns the compensation current the controller of cycle k applies.
  double on_sample(double position, double current, double dt, bool update) {
    const double previous = feso_.compensation_current();
    if (update) feso_.step(position, current, dt);
    return feso_.parameters().compensation_delay_cycles == 0 ? feso_.compensation_current()
                                                             : previous;
  }

  const Feso& observer() const { return feso_; }

 private:
  Feso feso_;
};

}  // namespace servo
