#include "components/simulated_rig.h"

#include <cmath>

namespace servo::components {

SimulatedRig::SimulatedRig(const RigParameters& truth, const DisturbanceSchedule& disturbances,
                           double period, double truth_b0, const DriveLimits& limits,
                           const DriveSideConfig& drive, const PlantState& initial)
    : rig_(truth, disturbances, period, truth_b0),
      limiter_(limits),
      drive_(drive),
      period_(period) {
  rig_.reset(initial);
}

RigSample SimulatedRig::begin_cycle() {
  if (sampled_) rig_.apply(held_);
  sampled_ = true;
  const RigSample s = rig_.sample();
  last_motor_speed_ = s.measured.motor_speed;
  return s;
}

double SimulatedRig::accept(const DriveCommandSample& c, double motor_speed) {
  if (!c.enable || !c.current_mode) return 0.0;
  if (std::isfinite(c.current_command) &&
      std::fabs(c.current_command) > drive_.reject_current_above) {
    ++rejected_;
    return 0.0;
  }
  return limiter_.limit(c.current_command, motor_speed, period_);
}

void SimulatedRig::end_cycle(const DriveCommandSample* command) {
  if (command) {
    last_accepted_ = accept(*command, last_motor_speed_);
    held_ = last_accepted_;
    missing_periods_ = 0;
    return;
  }
  // Hold the last command through a late cycle or two, then stop.
  if (++missing_periods_ < drive_.command_timeout_periods) {
    held_ = last_accepted_;
  } else {
    last_accepted_ = 0.0;
    held_ = 0.0;
  }
}

DriveSideStatus SimulatedRig::drive_status() const {
  DriveSideStatus s;
  s.rejected_commands = rejected_ + static_cast<std::uint32_t>(limiter_.counters().rejected);
  s.truth_valid = true;
  return s;
}

}  // namespace servo::components
