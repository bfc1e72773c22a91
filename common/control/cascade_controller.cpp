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
  if (p.law == PositionLaw::kDsftsc) dsftsc_ = std::make_unique<Dsftsc>(p.dsftsc, p.model);
  if (p.law == PositionLaw::kDsc) {
    DscParameters dsc = p.dsc;
    if (p.dsc_speed_limited) dsc.load_speed_limit = p.speed_limit / p.nominal.gear_ratio;
    dsc_ = std::make_unique<Dsc>(dsc, p.nominal);
  }
}

double CascadeController::position_law(const ControlInputs& in, ControlOutputs& out) {
  const double x = in.measured.load_position;
  switch (p_.law) {
    case PositionLaw::kDsftsc: {
      const double ps = p_.units.position_scale;
      dsftsc_->model().set_adaptation(driving_ &&
                                      !(p_.freeze_adaptation_when_saturated && saturated_));
      const DsftscStep s = dsftsc_->step(x * ps, in.reference * ps, in.reference_next * ps);
      const double limit_model = p_.speed_limit * p_.units.speed_scale;
      const double applied = clamp(s.input, -limit_model, limit_model);
      saturated_ = applied != s.input;
      dsftsc_->applied(applied);
      const Eigen::Vector3d& theta = dsftsc_->model().theta();
      out.epsilon = s.epsilon;
      out.varsigma = s.varsigma;
      out.rho1 = theta(0);
      out.rho2 = theta(1);
      out.sigma0 = theta(2);
      out.prediction_error = s.prediction_error;
      return applied / p_.units.speed_scale;
    }
    case PositionLaw::kProportional: {
      const double load_rate =
          p_.velocity_feedforward * in.reference_rate + p_.position_gain * (in.reference - x);
      return p_.nominal.gear_ratio * load_rate;
    }
    case PositionLaw::kDsc:
      break;
  }
  return 0.0;
}

ControlOutputs CascadeController::step(const ControlInputs& in) {
  ControlOutputs out = held_;
  out.position_error = in.measured.load_position - in.reference;
  out.compensation_current = p_.feso_compensation ? in.compensation_current : 0.0;
  double current = 0.0;
  if (p_.law == PositionLaw::kDsc) {
    const DscStep s = dsc_->step(in.measured, in.reference, in.reference_rate, dt_);
    out.speed_command = clamp(p_.nominal.gear_ratio * (in.reference_rate - p_.dsc.k1 * s.e1),
                              -p_.speed_limit, p_.speed_limit);
    current = s.current + out.compensation_current;
  } else {
    // The law runs on the multiples of N; a sample that never came (real
    // time, best effort) delays it to the next cycle instead of skipping it.
    if (in.cycle >= next_law_cycle_) {
      speed_command_ = clamp(position_law(in, out), -p_.speed_limit, p_.speed_limit);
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
  if (dsftsc_) {
    // The history the law would have had one and two position samples ago,
    // moving at the measured speed, so its first sample continues the motion.
    const double ps = p_.units.position_scale;
    const double period = dt_ * p_.position_period_cycles;
    const double x = in.measured.load_position;
    const double v = in.measured.load_speed;
    dsftsc_->reset((x - v * period) * ps, (x - 2.0 * v * period) * ps,
                   (in.reference - in.reference_rate * period) * ps,
                   speed_command_ * p_.units.speed_scale);
  }
  if (dsc_) dsc_->reset(in.measured, in.reference, in.reference_rate, in.reference_acceleration);
  held_ = ControlOutputs{};
  saturated_ = false;
  next_law_cycle_ = in.cycle;
}

}  // namespace servo
