#include "control/cascade_controller.h"

#include <stdexcept>

#include "control/signal_math.h"

namespace servo {

CascadeController::CascadeController(const CascadeParameters& p, double base_period)
    : p_(p), dt_(base_period), speed_loop_([&] {
        PiSpeedParameters s = p.speed_loop;
        s.current_limit = p.current_limit;
        return s;
      }()) {
  if (p.position_period_cycles < 1)
    throw std::invalid_argument("controller " + p.id + ": position period must be >= 1 cycle");
  if (!(base_period > 0.0)) throw std::invalid_argument("controller: base period must be > 0");
  const LawEntry* entry = nullptr;
  try {
    entry = &law_named(p.law);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("controller " + p.id + ": " + e.what());
  }
  law_output_ = entry->output;
  law_ = entry->make(p, base_period);
}

ControlOutputs CascadeController::step(const ControlInputs& in) {
  ControlOutputs out = held_;
  out.position_error = in.measured.load_position - in.reference;
  out.compensation_current = p_.feso_compensation ? in.compensation_current : 0.0;
  double current = 0.0;
  if (law_output_ == LawOutput::kCurrent) {
    current = law_->step(in, out) + out.compensation_current;
  } else {
    // The law runs on the multiples of N; a sample that never came (real
    // time, best effort) delays it to the next cycle instead of skipping it.
    if (in.cycle >= next_law_cycle_) {
      speed_command_ = clamp(law_->step(in, out), -p_.speed_limit, p_.speed_limit);
      held_ = out;
      const auto n = static_cast<unsigned long long>(p_.position_period_cycles);
      next_law_cycle_ = (in.cycle / n + 1) * n;
    }
    out.speed_command = speed_command_;
    current =
        speed_loop_.step(speed_command_, in.measured.motor_speed, dt_) + out.compensation_current;
  }
  out.current_command = clamp(current, -p_.current_limit, p_.current_limit);
  return out;
}

void CascadeController::seed(const ControlInputs& in, double applied_current) {
  const double compensation = p_.feso_compensation ? in.compensation_current : 0.0;
  speed_command_ = in.measured.motor_speed;
  speed_loop_.seed(applied_current - compensation, 0.0);
  law_->seed(in, speed_command_);
  held_ = ControlOutputs{};
  next_law_cycle_ = in.cycle;
}

}  // namespace servo
