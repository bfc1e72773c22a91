#pragma once
#include "control/rig_model.h"

namespace servo {

// What the cascade and its position law see each cycle.
struct ControlInputs {
  unsigned long long cycle = 0;
  PlantState measured;
  double reference = 0.0;               // x_d(k), rad
  double reference_rate = 0.0;          // x_d'(k), rad/s
  double reference_next = 0.0;          // x_d one position period ahead, rad
  double reference_acceleration = 0.0;  // x_d''(k), rad/s^2
  double compensation_current = 0.0;    // -z5/b0 from the observer, A
};

// What the cascade commands, with the law's internals for the trace.
struct ControlOutputs {
  double speed_command = 0.0;    // w_md, rad/s (motor)
  double current_command = 0.0;  // A
  double compensation_current = 0.0;
  double position_error = 0.0;  // x - x_d, rad
  double epsilon = 0.0, varsigma = 0.0;
  double rho1 = 0.0, rho2 = 0.0, sigma0 = 0.0;
  double prediction_error = 0.0;  // model units
};

}  // namespace servo
