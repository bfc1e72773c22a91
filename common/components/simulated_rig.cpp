#include "components/simulated_rig.h"

#include <cmath>

namespace servo::components {

namespace {

QuickStopConfig with_rig_limits(QuickStopConfig c, double period, const DriveLimits& limits) {
  c.period = period;
  c.current_limit = limits.current_limit;
  return c;
}

}  // namespace

SimulatedRig::SimulatedRig(const RigParameters& truth, const DisturbanceSchedule& disturbances,
                           double period, double truth_b0, const DriveLimits& limits,
                           const DriveSideConfig& drive, const PlantState& initial)
    : rig_(truth, disturbances, period, truth_b0),
      limiter_(limits),
      drive_(drive),
      quick_stop_(with_rig_limits(drive.quick_stop, period, limits)),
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
  // The quick stop holds a late command through jitter, and stops the motor
  // by itself when commands are lost.
  servo::DriveCommandSample period_command;
  if (command) {
    period_command.present = true;
    period_command.enable = command->enable && command->current_mode;
    period_command.current = accept(*command, last_motor_speed_);
  }
  held_ = quick_stop_.step(period_command, last_motor_speed_);
}

DriveStatus SimulatedRig::drive_status() const {
  DriveStatus s;
  s.present = true;
  s.rejected_commands = rejected_ + static_cast<std::uint32_t>(limiter_.counters().rejected);
  s.truth_valid = true;
  s.safe_stop_latched = quick_stop_.latched();
  s.set_reason(quick_stop_.reason());
  return s;
}

}  // namespace servo::components
