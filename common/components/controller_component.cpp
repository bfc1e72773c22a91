#include "components/controller_component.h"

#include <limits>

namespace servo::components {

ControllerComponent::ControllerComponent(const CascadeParameters& p, double period,
                                         const ControllerFaultInjection& fault)
    : controller_(p, period),
      id_(p.id),
      period_(period),
      position_period_cycles_(p.position_period_cycles),
      fault_(fault) {}

bool ControllerComponent::step(const ControllerCycleInputs& in, ControllerOutputSample& out) {
  seeded_last_step_ = false;
  if (!in.reference) return false;
  const std::uint64_t k = in.rig.cycle;
  // Before the first estimate the observer is at rest: no compensation, the
  // very value an observer at rest gives (-z5/b0 with z5 = 0 is -0.0), so
  // traces equal the in-process run's bit for bit.
  const double compensation = in.estimate ? in.estimate->compensation_current : -0.0;
  ControlInputs c;
  c.cycle = k;
  c.measured = in.rig.measured;
  // A late Reference (real time) is the newest one carried forward to k.
  const double reference_age =
      (static_cast<double>(k) - static_cast<double>(in.reference->cycle)) * period_;
  const ReferenceSample r = extrapolate(in.reference->value, reference_age);
  c.reference = r.position;
  c.reference_rate = r.velocity;
  c.reference_next = preview_position(r, position_period_cycles_ * period_);
  c.reference_acceleration = r.acceleration;
  // Driving: the supervisor applies this instance's output in cycle k, as
  // its status after k - 1 says (active and RUNNING). Without a fresh
  // status nothing is assumed to have changed.
  const bool status_fresh = k > 0 && in.status && in.status->snapshot.cycle == k - 1;
  const bool driving = k == 0 || (status_fresh ? in.status->announced_controller == id_ &&
                                                     in.status->announced_state ==
                                                         supervision::SupervisorState::kRunning
                                               : was_driving_);
  if (!started_) {
    // Cycle 0: every instance starts from the measured state at rest.
    ControlInputs seed = c;
    seed.compensation_current = 0.0;
    controller_.seed(seed, 0.0);
    started_ = true;
  } else if (driving && !was_driving_) {
    // Switched to, or started: continue from the current the motor has now.
    c.compensation_current = compensation;
    controller_.seed(c, in.rig.measured_current);
    seeded_last_step_ = true;
  }
  was_driving_ = driving;
  // Cycle 0 has no status yet: every instance adapts on its first sample,
  // as the in-process run does; from then on only the driving one.
  controller_.set_driving(driving);
  c.compensation_current = compensation;
  ControlOutputs o = controller_.step(c);
  if (fault_.kind != ControllerFaultInjection::Kind::kNone && k >= fault_.from_cycle)
    o.current_command = fault_.kind == ControllerFaultInjection::Kind::kNan
                            ? std::numeric_limits<double>::quiet_NaN()
                            : fault_.current;
  out.cycle = k;
  out.time_s = in.rig.time;
  out.controller_id = id_;
  out.outputs = o;
  out.valid = true;
  return true;
}

}  // namespace servo::components
