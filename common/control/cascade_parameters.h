#pragma once
#include <string>

#include "control/characteristic_model.h"
#include "control/dsc.h"
#include "control/dsftsc.h"
#include "control/law_settings.h"
#include "control/pi_speed.h"
#include "control/rig_model.h"

namespace servo {

// The characteristic model works in these units (the DSFTSC gains are not
// unit-invariant): x in degrees or radians of the load, u in RPM or rad/s.
struct ModelUnits {
  double position_scale = 180.0 / 3.14159265358979323846;      // model units per rad
  double speed_scale = 60.0 / (2.0 * 3.14159265358979323846);  // model units per rad/s
};

// One controller of a set: the cascade's settings, the registered law it runs
// (control/law_registry.h) and that law's parameters. The paper's laws keep
// typed blocks here (the comparisons and the sweep change them); a law added
// later reads its numbers into `settings`.
struct CascadeParameters {
  std::string id = "dsftsc_feso";
  std::string law = "dsftsc";       // a name in the law registry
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
  LawSettings settings;  // the numbers of `law`'s own block, for laws without a typed one
};

}  // namespace servo
