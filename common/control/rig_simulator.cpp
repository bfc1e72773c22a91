#include "control/rig_simulator.h"

#include <stdexcept>

namespace servo {

bool DisturbanceSchedule::add(const TorqueDisturbance& d) {
  if (count == kMax) return false;
  items[count++] = d;
  return true;
}

RigInputs DisturbanceSchedule::at(double t, double current) const {
  RigInputs in;
  in.current = current;
  for (std::size_t i = 0; i < count; ++i) {
    const TorqueDisturbance& d = items[i];
    if (t < d.start || t >= d.end) continue;
    if (d.side == TorqueDisturbance::Side::kMotor)
      in.motor_side_torque += d.torque;
    else
      in.load_side_torque += d.torque;
  }
  return in;
}

RigSimulator::RigSimulator(const RigParameters& p, const DisturbanceSchedule& schedule,
                           double period, double truth_b0)
    : model_(p), schedule_(schedule), period_(period), truth_b0_(truth_b0) {
  if (!(period > 0.0)) throw std::invalid_argument("rig simulator: period must be > 0");
}

void RigSimulator::reset(const PlantState& initial) {
  state_ = initial;
  applied_current_ = 0.0;
  cycle_ = 0;
}

RigSample RigSimulator::sample() const {
  RigSample s;
  s.cycle = cycle_;
  s.time = time();
  s.measured = state_;
  s.measured_current = applied_current_;
  const RigInputs in = schedule_.at(s.time, applied_current_);
  s.disturbance_torque =
      in.motor_side_torque + in.load_side_torque / model_.parameters().gear_ratio;
  s.lumped_disturbance = model_.lumped_disturbance(state_, in, truth_b0_);
  return s;
}

void RigSimulator::apply(double current_command) {
  applied_current_ = model_.applied_current(current_command);
  model_.advance(state_, schedule_.at(time(), applied_current_), period_);
  ++cycle_;
}

}  // namespace servo
