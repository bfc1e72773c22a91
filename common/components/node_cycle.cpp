#include "components/node_cycle.h"

#include <stdexcept>

namespace servo::components {

NodeCycle::NodeCycle(Rig& rig, ObserverComponent observer,
                     std::vector<ControllerComponent> controllers, SupervisorComponent supervisor,
                     int compensation_delay_cycles)
    : rig_(rig),
      observer_(std::move(observer)),
      controllers_(std::move(controllers)),
      supervisor_(std::move(supervisor)) {
  if (controllers_.empty() ||
      controllers_.size() > static_cast<std::size_t>(supervision::kMaxControllers))
    throw std::invalid_argument("servo-node hosts 1 to 8 controllers");
  record_.controller_count = static_cast<int>(controllers_.size());
  if (compensation_delay_cycles != 0 && compensation_delay_cycles != 1)
    throw std::invalid_argument("the compensation delay is 0 or 1 cycles");
  estimate_first_ = compensation_delay_cycles == 0;
}

void NodeCycle::set_timing(std::uint32_t deadline_misses, double command_latency_us) {
  deadline_misses_ = deadline_misses;
  command_latency_us_ = command_latency_us;
}

const NodeCycleRecord& NodeCycle::step(const supervision::OperatorRequest& request) {
  NodeCycleRecord& r = record_;
  r.rig = rig_.begin_cycle();
  r.drive = rig_.drive_status();
  r.deadline_misses = deadline_misses_;
  r.command_latency_us = command_latency_us_;
  const std::uint64_t k = r.rig.cycle;
  // Reference(k) went out with the decision of k - 1, unless this is the
  // first cycle.
  if (!have_next_reference_ || next_reference_.cycle != k) {
    supervisor_.reference_due(k, next_reference_);
    have_next_reference_ = true;
  }
  r.reference = next_reference_;

  ControllerCycleInputs in;
  in.rig = r.rig;
  in.reference = &r.reference;
  // The estimate of this cycle (delay 0) or of the previous one, and the
  // status after the previous cycle, as the services use them.
  if (estimate_first_) {
    r.estimate = observer_.step(r.rig);
    in.estimate = &r.estimate;
  } else {
    in.estimate = have_previous_ ? &previous_estimate_ : nullptr;
  }
  in.status = have_previous_ ? &previous_status_ : nullptr;
  SupervisorCycleInputs s;
  s.cycle = k;
  s.rig_present = true;
  s.motor_speed = r.rig.measured.motor_speed;
  s.load_position = r.rig.measured.load_position;
  s.rig_deadline_misses = deadline_misses_;
  s.command_latency_us = command_latency_us_;
  for (std::size_t i = 0; i < controllers_.size(); ++i) {
    r.output_present[i] = controllers_[i].step(in, r.outputs[i]);
    s.outputs[i] = r.output_present[i] ? &r.outputs[i] : nullptr;
  }
  if (!estimate_first_) r.estimate = observer_.step(r.rig);
  // In one process the observer never goes missing: its estimate is of k.
  s.observer_present = true;
  s.observer_cycle = r.estimate.cycle;
  s.drive = r.drive;  // present: the rig reported it
  s.request = request;

  SupervisorCycleOutputs out;
  supervisor_.step(s, out);
  r.command = out.command;
  r.status = out.status;
  r.fault_entered = out.decision.fault_entered;
  r.run_ended = out.decision.run_ended;
  r.stop_started = out.decision.stop_started;
  r.stop_ended = out.decision.stop_ended;
  r.stop_stood_still = out.decision.stop_stood_still;
  r.operator_outcome = out.decision.operator_outcome;
  next_reference_ = out.next_reference;
  rig_.end_cycle(&r.command);

  previous_estimate_ = r.estimate;
  previous_status_ = r.status;
  have_previous_ = true;
  return r;
}

}  // namespace servo::components
