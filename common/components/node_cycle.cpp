#include "components/node_cycle.h"

#include <stdexcept>

#include "components/supervisor_cycle_inputs.h"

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
  SupervisorSamples held;
  held.cycle = k;
  for (std::size_t i = 0; i < controllers_.size(); ++i) {
    r.output_present[i] = controllers_[i].step(in, r.outputs[i]);
    held.outputs[i] = r.output_present[i] ? &r.outputs[i] : nullptr;
  }
  if (!estimate_first_) r.estimate = observer_.step(r.rig);
  // In one process the rig and the observer never go missing: RigState(k)
  // and the estimate of k.
  const RigReport rig = rig_report(r.rig, r.drive, deadline_misses_, command_latency_us_);
  held.rig = &rig;
  held.observer_cycle = &r.estimate.cycle;
  held.request = request;
  const SupervisorCycleInputs s = supervisor_cycle_inputs(held);

  SupervisorCycleOutputs out;
  supervisor_.step(s, out);
  r.command = out.command;
  r.status = out.status;
  r.events = out.events;
  next_reference_ = out.next_reference;
  rig_.end_cycle(&r.command);

  previous_estimate_ = r.estimate;
  previous_status_ = r.status;
  have_previous_ = true;
  return r;
}

}  // namespace servo::components
