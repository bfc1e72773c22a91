// Backstepping dynamic surface control (section 6.1): a whole cascade of its
// own, commanding current every cycle.
#include <memory>

#include "control/dsc.h"
#include "control/law_registry.h"
#include "control/signal_math.h"

namespace servo {
namespace {

DscParameters limited(const CascadeParameters& p) {
  DscParameters dsc = p.dsc;
  if (p.dsc_speed_limited) dsc.load_speed_limit = p.speed_limit / p.nominal.gear_ratio;
  return dsc;
}

class DscLaw final : public PositionLaw {
 public:
  DscLaw(const CascadeParameters& p, double base_period)
      : law_(limited(p), p.nominal),
        dt_(base_period),
        k1_(p.dsc.k1),
        gear_ratio_(p.nominal.gear_ratio),
        speed_limit_(p.speed_limit) {}

  double step(const ControlInputs& in, ControlOutputs& out) override {
    const DscStep s = law_.step(in.measured, in.reference, in.reference_rate, dt_);
    // The speed it implies, for the trace: DSC has no speed loop.
    out.speed_command =
        clamp(gear_ratio_ * (in.reference_rate - k1_ * s.e1), -speed_limit_, speed_limit_);
    return s.current;
  }

  void seed(const ControlInputs& in, double) override {
    law_.reset(in.measured, in.reference, in.reference_rate, in.reference_acceleration);
  }

 private:
  Dsc law_;
  double dt_;
  double k1_;
  double gear_ratio_;
  double speed_limit_;
};

}  // namespace

LawEntry dsc_law_entry() {
  LawEntry e;
  e.name = "dsc";
  e.summary = "backstepping dynamic surface control, current every cycle";
  e.output = LawOutput::kCurrent;
  e.default_period = LawPeriod::kBasePeriod;
  e.make = [](const CascadeParameters& p, double base_period) -> std::unique_ptr<PositionLaw> {
    return std::make_unique<DscLaw>(p, base_period);
  };
  return e;
}

}  // namespace servo
