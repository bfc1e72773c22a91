#include "components/supervisor_component.h"

#include <chrono>

namespace servo::components {

SupervisorComponent::SupervisorComponent(const supervision::SupervisorConfig& config,
                                         const ReferenceProfile& reference, double period)
    : core_(config), reference_(reference), period_(period), latency_(2000) {
  fallback_ = core_.controller_index(config.fallback_controller);
  driving_ = core_.controller_index(config.initial_controller);
}

ReferenceMessage SupervisorComponent::reference_at(std::uint64_t cycle) const {
  // The time is cycle * period, the same arithmetic as the rig's clock; the
  // profile runs on the run's time (the same from cycle 0, as auto starts).
  const double t = static_cast<double>(cycle) * period_;
  const double run_t =
      cycle >= run_origin_ ? static_cast<double>(cycle - run_origin_) * period_ : 0.0;
  ReferenceSample value = reference_.at(run_t);
  value.position += run_position_offset_;
  return ReferenceMessage{cycle, t, value};
}

bool SupervisorComponent::reference_due(std::uint64_t cycle, ReferenceMessage& out) const {
  if (next_reference_cycle_ == cycle) return false;
  out = reference_at(cycle);
  return true;
}

void SupervisorComponent::step(const SupervisorCycleInputs& in, SupervisorCycleOutputs& out) {
  const std::uint64_t k = in.cycle;
  const double t = static_cast<double>(k) * period_;
  if (in.rig_present) {
    if (in.command_latency_us > 0.0)
      latency_.record(std::chrono::nanoseconds(static_cast<int64_t>(in.command_latency_us * 1e3)));
    deadline_misses_ = in.rig_deadline_misses;
  }
  supervision::SupervisorInputs s;
  s.cycle = k;
  s.rig.present = in.rig_present;
  s.rig.cycle = k;
  s.rig.motor_speed = in.motor_speed;
  for (int i = 0; i < core_.controller_count(); ++i) {
    const ControllerOutputSample* o = in.outputs[static_cast<std::size_t>(i)];
    auto& c = s.controllers[static_cast<std::size_t>(i)];
    c.present = o && o->cycle == k;
    if (!o) continue;
    c.cycle = o->cycle;
    c.current_command = o->outputs.current_command;
    c.speed_command = o->outputs.speed_command;
    c.valid = o->valid;
    c.restarted = in.restarted[static_cast<std::size_t>(i)];
  }
  s.observer.present = in.observer_present;
  s.observer.cycle = in.observer_cycle;
  s.drive = in.drive;
  s.request = in.request;
  out.decision = core_.step(s);
  const supervision::SupervisorDecision& d = out.decision;
  driving_ = d.next_controller;
  out.events = events_of(d, core_.switch_log());

  out.command.cycle = k;
  out.command.time_s = t;
  out.command.current_command = d.current;
  out.command.enable = d.enable;
  out.command.current_mode = d.enable;
  // A start decided now runs from k + 1: so does the experiment's time.
  // And it starts where the load is.
  if (d.seed_controller >= 0 && d.status.state == supervision::SupervisorState::kArmed) {
    run_origin_ = k + 1;
    run_position_offset_ = in.rig_present ? in.load_position - reference_.at(0.0).position : 0.0;
  }
  out.next_reference = reference_at(k + 1);
  next_reference_cycle_ = k + 1;

  if (k % 100 == 0) timing_ = latency_.summary();
  SupervisorStatusSample& st = out.status;
  st.snapshot = d.status;
  st.snapshot.cycle = k;
  st.snapshot.time_s = t;
  // Like the controller, the state is the one in force from the next cycle:
  // a start decided now runs from k + 1.
  const bool starts_next =
      d.seed_controller >= 0 && d.status.state == supervision::SupervisorState::kArmed;
  st.announced_state = starts_next ? supervision::SupervisorState::kRunning : d.status.state;
  st.announced_controller = core_.controller_id(d.next_controller);
  st.deadline_misses = deadline_misses_;
  st.latency_min_us = runtime::to_microseconds(timing_.min);
  st.latency_median_us = runtime::to_microseconds(timing_.median);
  st.latency_p99_us = runtime::to_microseconds(timing_.p99);
  st.latency_max_us = runtime::to_microseconds(timing_.max);
}

}  // namespace servo::components
