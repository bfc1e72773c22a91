#pragma once
#include "control/cascade_parameters.h"
#include "control/control_signals.h"

namespace servo {

// A control law the cascade runs (control/cascade_controller.h). Built once
// per controller (construction may allocate); step() runs in the control
// loop and must not allocate, lock or do I/O.
class PositionLaw {
 public:
  virtual ~PositionLaw() = default;

  // A speed law (LawOutput::kSpeed) runs every position period and returns
  // the motor-speed command w_md, rad/s, which the cascade clamps and its PI
  // speed loop turns into current. A current law (LawOutput::kCurrent) runs
  // every cycle, sets out.speed_command for the trace and returns the current,
  // A; the cascade adds the FESO compensation and clamps. Either may fill the
  // internals of `out` (epsilon, rho1, ...).
  virtual double step(const ControlInputs& in, ControlOutputs& out) = 0;

  // Bumpless start or switch: continue from the measured state. For a speed
  // law, `speed_command` is the w_md the cascade will hold until the law's
  // next sample (the measured motor speed).
  virtual void seed(const ControlInputs& in, double speed_command) {
    (void)in;
    (void)speed_command;
  }

  // false while the controller shadows another one: a law that learns from
  // the plant's response must not learn from someone else's input.
  virtual void set_driving(bool driving) { (void)driving; }
};

}  // namespace servo
