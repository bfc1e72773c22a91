// The paper's law: DSFTSC on the adaptive characteristic model, eq. (23-32),
// at the position period, in the model's units.
#include <memory>

#include "control/dsftsc.h"
#include "control/law_registry.h"
#include "control/signal_math.h"

namespace servo {
namespace {

class DsftscLaw final : public PositionLaw {
 public:
  DsftscLaw(const CascadeParameters& p, double base_period)
      : law_(p.dsftsc, p.model),
        units_(p.units),
        speed_limit_(p.speed_limit),
        freeze_when_saturated_(p.freeze_adaptation_when_saturated),
        period_(base_period * p.position_period_cycles) {}

  double step(const ControlInputs& in, ControlOutputs& out) override {
    const double ps = units_.position_scale;
    law_.model().set_adaptation(driving_ && !(freeze_when_saturated_ && saturated_));
    const DsftscStep s =
        law_.step(in.measured.load_position * ps, in.reference * ps, in.reference_next * ps);
    const double limit_model = speed_limit_ * units_.speed_scale;
    const double applied = clamp(s.input, -limit_model, limit_model);
    saturated_ = applied != s.input;
    law_.applied(applied);
    const Eigen::Vector3d& theta = law_.model().theta();
    out.epsilon = s.epsilon;
    out.varsigma = s.varsigma;
    out.rho1 = theta(0);
    out.rho2 = theta(1);
    out.sigma0 = theta(2);
    out.prediction_error = s.prediction_error;
    return applied / units_.speed_scale;
  }

  // The history the law would have had one and two position samples ago,
  // moving at the measured speed, so its first sample continues the motion.
  void seed(const ControlInputs& in, double speed_command) override {
    const double ps = units_.position_scale;
    const double x = in.measured.load_position;
    const double v = in.measured.load_speed;
    law_.reset((x - v * period_) * ps, (x - 2.0 * v * period_) * ps,
               (in.reference - in.reference_rate * period_) * ps,
               speed_command * units_.speed_scale);
    saturated_ = false;
  }

  void set_driving(bool driving) override { driving_ = driving; }

 private:
  Dsftsc law_;
  ModelUnits units_;
  double speed_limit_;
  bool freeze_when_saturated_;
  double period_;
  bool saturated_ = false;  // the last sample's w_md was clamped
  bool driving_ = true;
};

}  // namespace

LawEntry dsftsc_law_entry() {
  LawEntry e;
  e.name = "dsftsc";
  e.summary = "discrete second-order fast terminal sliding mode on the characteristic model";
  e.output = LawOutput::kSpeed;
  e.default_period = LawPeriod::kPositionPeriod;
  e.uses_characteristic_model = true;
  e.make = [](const CascadeParameters& p, double base_period) -> std::unique_ptr<PositionLaw> {
    return std::make_unique<DsftscLaw>(p, base_period);
  };
  return e;
}

}  // namespace servo
