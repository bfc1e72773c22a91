// A PD position law on the tracking error, the registry's worked example
// (docs/design.md, "Adding a control law"): w_md = N (kp e + kd de/dt), with
// e = x_d - x at the load and de/dt = x_d' - x' from the measured load speed
// (no differentiation of a quantised position).
#include <limits>
#include <memory>

#include "control/law_registry.h"

namespace servo {
namespace {

class PdLaw final : public PositionLaw {
 public:
  explicit PdLaw(const CascadeParameters& p)
      : kp_(p.settings.at("kp_per_s")),
        kd_(p.settings.at("kd")),
        gear_ratio_(p.nominal.gear_ratio) {}

  double step(const ControlInputs& in, ControlOutputs&) override {
    const double error = in.reference - in.measured.load_position;
    const double error_rate = in.reference_rate - in.measured.load_speed;
    return gear_ratio_ * (kp_ * error + kd_ * error_rate);
  }

 private:
  double kp_;
  double kd_;
  double gear_ratio_;
};

}  // namespace

LawEntry pd_law_entry() {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  LawEntry e;
  e.name = "pd";
  e.summary = "PD on the tracking error (the example of docs/design.md)";
  e.output = LawOutput::kSpeed;
  e.default_period = LawPeriod::kBasePeriod;
  e.keys = {{"kp_per_s", 0.0, kInf}, {"kd", 0.0, kInf}};
  e.make = [](const CascadeParameters& p, double) -> std::unique_ptr<PositionLaw> {
    return std::make_unique<PdLaw>(p);
  };
  return e;
}

}  // namespace servo
