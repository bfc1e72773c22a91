#pragma once
#include <memory>

#include "control/cascade_parameters.h"
#include "control/control_signals.h"
#include "control/law_registry.h"
#include "control/pi_speed.h"
#include "control/position_law.h"

namespace servo {

// The cascade the paper implies: a position law producing the motor-speed
// command w_md (the characteristic model's input) every N cycles, a PI speed
// loop every cycle turning w_md into current, and the FESO compensation
// u_c = -z5/b0 added to the current where enabled. A law that commands
// current itself (DSC) skips the speed loop. The law is the registered one
// that CascadeParameters::law names (control/law_registry.h).
class CascadeController {
 public:
  CascadeController(const CascadeParameters& p, double base_period);

  ControlOutputs step(const ControlInputs& in);
  // Bumpless start or switch: the laws are seeded from the measured state
  // and the last applied current, so the next command continues from it.
  void seed(const ControlInputs& in, double applied_current);
  // A controller that runs in the shadow of another one sees a plant driven
  // by someone else's input: its characteristic model must not learn from
  // that. Driving (the default) adapts; shadowing freezes the estimates.
  void set_driving(bool driving) { law_->set_driving(driving); }

  const CascadeParameters& parameters() const { return p_; }

 private:
  CascadeParameters p_;
  double dt_;
  PiSpeedLoop speed_loop_;
  LawOutput law_output_;
  std::unique_ptr<PositionLaw> law_;
  double speed_command_ = 0.0;
  unsigned long long next_law_cycle_ = 0;  // the position law runs from this cycle on
  ControlOutputs held_;                    // law internals held between position samples
};

}  // namespace servo
