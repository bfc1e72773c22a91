// The industry cascade's position law: P with velocity feed-forward.
#include <memory>

#include "control/law_registry.h"

namespace servo {
namespace {

class ProportionalLaw final : public PositionLaw {
 public:
  explicit ProportionalLaw(const CascadeParameters& p)
      : gain_(p.position_gain),
        feedforward_(p.velocity_feedforward),
        gear_ratio_(p.nominal.gear_ratio) {}

  double step(const ControlInputs& in, ControlOutputs&) override {
    const double load_rate =
        feedforward_ * in.reference_rate + gain_ * (in.reference - in.measured.load_position);
    return gear_ratio_ * load_rate;
  }

 private:
  double gain_;
  double feedforward_;
  double gear_ratio_;
};

}  // namespace

LawEntry proportional_law_entry() {
  LawEntry e;
  e.name = "proportional";
  e.summary = "P position with velocity feed-forward (the industry cascade)";
  e.output = LawOutput::kSpeed;
  e.default_period = LawPeriod::kBasePeriod;
  e.make = [](const CascadeParameters& p, double) -> std::unique_ptr<PositionLaw> {
    return std::make_unique<ProportionalLaw>(p);
  };
  return e;
}

}  // namespace servo
