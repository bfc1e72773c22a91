#include "components/observer_component.h"

namespace servo::components {

ObserverComponent::ObserverComponent(const FesoParameters& p, double period, long gap_reset_periods)
    : feso_(p),
      period_(period),
      gap_reset_periods_(static_cast<std::uint64_t>(gap_reset_periods)) {}

EstimateSample ObserverComponent::step(const RigSample& s) {
  const bool gap = started_ && s.cycle > last_cycle_ + gap_reset_periods_;
  if (!started_ || gap || s.cycle <= last_cycle_) {
    last_gap_ = started_ && s.cycle > last_cycle_ ? s.cycle - last_cycle_ : 0;
    feso_.reset(s.measured.load_position);
    started_ = true;
    ++resets_;
  } else {
    const double dt = static_cast<double>(s.cycle - last_cycle_) * period_;
    feso_.step(s.measured.load_position, s.measured_current, dt);
  }
  last_cycle_ = s.cycle;
  last_.cycle = s.cycle;
  last_.time_s = s.time;
  last_.z = feso_.estimate();
  last_.compensation_current = feso_.compensation_current();
  return last_;
}

}  // namespace servo::components
