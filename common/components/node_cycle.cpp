#include "components/node_cycle.h"

#include "components/supervisor_cycle_inputs.h"

namespace servo::components {

NodeCycle::NodeCycle(Rig& rig, ObserverComponent observer,
                     std::vector<ControllerComponent> controllers, SupervisorComponent supervisor,
                     int compensation_delay_cycles)
    : rig_(rig),
      control_(std::move(observer), std::move(controllers), compensation_delay_cycles),
      supervisor_(std::move(supervisor)) {
  record_.controller_count = control_.controller_count();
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

  // The status after the previous cycle, as the services use it.
  control_.step(r.rig, r.reference, have_previous_ ? &previous_status_ : nullptr, r.control);
  SupervisorSamples held;
  held.cycle = k;
  for (std::size_t i = 0; i < static_cast<std::size_t>(r.controller_count); ++i)
    held.outputs[i] = r.control.output_present[i] ? &r.control.outputs[i] : nullptr;
  // In one process the rig and the observer never go missing: RigState(k)
  // and the estimate of k.
  const RigReport rig = rig_report(r.rig, r.drive, deadline_misses_, command_latency_us_);
  held.rig = &rig;
  held.observer_cycle = &r.control.estimate.cycle;
  held.request = request;
  const SupervisorCycleInputs s = supervisor_cycle_inputs(held);

  SupervisorCycleOutputs out;
  supervisor_.step(s, out);
  r.command = out.command;
  r.status = out.status;
  r.events = out.events;
  next_reference_ = out.next_reference;
  rig_.end_cycle(&r.command);

  previous_status_ = r.status;
  have_previous_ = true;
  return r;
}

}  // namespace servo::components
