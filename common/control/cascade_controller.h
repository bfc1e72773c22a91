#pragma once
#include <memory>
#include <string>

#include "control/dsc.h"
#include "control/dsftsc.h"
#include "control/pi_speed.h"
#include "control/rig_model.h"

namespace servo {

// The cascade the paper implies: a position law producing the motor-speed
// command w_md (the characteristic model's input) every N cycles, a PI speed
// loop every cycle turning w_md into current, and the FESO compensation
// u_c = -z5/b0 added to the current where enabled. DSC skips the speed loop
// and commands current directly.
enum class PositionLaw { kDsftsc, kDsc, kProportional };

// The characteristic model works in these units (the DSFTSC gains are not
// unit-invariant): x in degrees or radians of the load, u in RPM or rad/s.
struct ModelUnits {
  double position_scale = 180.0 / 3.14159265358979323846;      // model units per rad
  double speed_scale = 60.0 / (2.0 * 3.14159265358979323846);  // model units per rad/s
};

struct CascadeParameters {
  std::string id = "dsftsc_feso";
  PositionLaw law = PositionLaw::kDsftsc;
  int position_period_cycles = 20;  // N: the position law runs when cycle % N == 0
  bool feso_compensation = true;
  double speed_limit = 314.159;  // rad/s, clamps w_md
  double current_limit = 20.0;   // A, clamps the current command
  PiSpeedParameters speed_loop;
  DsftscParameters dsftsc;
  CharacteristicModelParameters model;
  ModelUnits units;
  DscParameters dsc;
  bool dsc_speed_limited = true;  // hold DSC's position feedback in a1 to speed_limit
  RigParameters nominal;          // what model-based laws believe
  // Input saturation corrupts the regression of eq. (25): while w_md sits on
  // the speed limit the switching-surface term drives sigma0 to its floor and
  // the next samples come out bang-bang. Freezing the adaptation for those
  // samples is the usual remedy (not in the paper; on by default).
  bool freeze_adaptation_when_saturated = true;
  double position_gain = 20.0;  // 1/s, proportional law
  double velocity_feedforward = 1.0;
};

struct ControlInputs {
  unsigned long long cycle = 0;
  PlantState measured;
  double reference = 0.0;               // x_d(k), rad
  double reference_rate = 0.0;          // x_d'(k), rad/s
  double reference_next = 0.0;          // x_d one position period ahead, rad
  double reference_acceleration = 0.0;  // x_d''(k), rad/s^2
  double compensation_current = 0.0;    // -z5/b0 from the observer, A
};

struct ControlOutputs {
  double speed_command = 0.0;    // w_md, rad/s (motor)
  double current_command = 0.0;  // A
  double compensation_current = 0.0;
  double position_error = 0.0;  // x - x_d, rad
  double epsilon = 0.0, varsigma = 0.0;
  double rho1 = 0.0, rho2 = 0.0, sigma0 = 0.0;
  double prediction_error = 0.0;  // model units
};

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
  void set_driving(bool driving) { driving_ = driving; }

  const CascadeParameters& parameters() const { return p_; }

 private:
  double position_law(const ControlInputs& in, ControlOutputs& out);

  CascadeParameters p_;
  double dt_;
  PiSpeedLoop speed_loop_;
  std::unique_ptr<Dsftsc> dsftsc_;
  std::unique_ptr<Dsc> dsc_;
  double speed_command_ = 0.0;
  bool saturated_ = false;  // the last position sample's w_md was clamped
  bool driving_ = true;
  unsigned long long next_law_cycle_ = 0;  // the position law runs from this cycle on
  double x_previous_model_ = 0.0;
  ControlOutputs held_;  // law internals held between position samples
};

}  // namespace servo
