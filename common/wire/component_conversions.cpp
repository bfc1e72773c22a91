#include "wire/component_conversions.h"

#include <type_traits>

#include "wire/control_conversions.h"

namespace servo::wire {

// The fixed storage of the components holds what the IDL's bounded strings do, no more.
static_assert(supervision::DriveStatus::kReasonCapacity - 1 ==
              std::remove_reference_t<decltype(servo::RigState().drive_fault_reason())>::max_size);
static_assert(
    supervision::kFaultReasonCapacity - 1 ==
    std::remove_reference_t<decltype(servo::SupervisorStatus().fault_reason())>::max_size);

servo::RigState to_idl(const RigSample& sample, const supervision::DriveStatus& drive,
                       std::uint32_t deadline_misses, double command_latency_us) {
  servo::RigState m = to_idl(sample, drive.rejected_commands);
  m.truth_valid(drive.truth_valid);
  if (!drive.truth_valid) {
    m.true_disturbance_torque(0.0);
    m.true_lumped_disturbance(0.0);
  }
  m.deadline_misses(deadline_misses);
  m.command_latency_us(command_latency_us);
  m.safe_stop_latched(drive.safe_stop_latched);
  m.drive_fault_reason(drive.reason);
  m.drive_fault(drive.fault);
  m.drive_error_code(drive.error_code);
  return m;
}

supervision::DriveStatus drive_status_of(const servo::RigState& m) {
  supervision::DriveStatus d;
  d.present = true;
  d.rejected_commands = m.rejected_commands();
  d.safe_stop_latched = m.safe_stop_latched();
  d.truth_valid = m.truth_valid();
  d.fault = m.drive_fault();
  d.error_code = m.drive_error_code();
  d.set_reason(std::string_view(m.drive_fault_reason().c_str(), m.drive_fault_reason().size()));
  return d;
}

servo::DisturbanceEstimate to_idl(const components::EstimateSample& e) {
  return to_idl(e.cycle, e.time_s, e.z, e.compensation_current);
}

servo::Reference to_idl(const components::ReferenceMessage& r) {
  return to_idl(r.cycle, r.time_s, r.value);
}

servo::ControllerOutput to_idl(const components::ControllerOutputSample& o) {
  servo::ControllerOutput m = to_idl(o.cycle, o.time_s, o.controller_id.view(), o.outputs);
  m.valid(o.valid);
  return m;
}

servo::DriveCommand to_idl(const components::DriveCommandSample& c) {
  servo::DriveCommand m = to_idl(c.cycle, c.time_s, c.current_command, c.enable);
  m.mode(c.current_mode ? servo::DRIVE_CURRENT : servo::DRIVE_DISABLED);
  return m;
}

servo::SupervisorState to_idl(supervision::SupervisorState s) {
  switch (s) {
    case supervision::SupervisorState::kIdle:
      return SUPERVISOR_IDLE;
    case supervision::SupervisorState::kArmed:
      return SUPERVISOR_ARMED;
    case supervision::SupervisorState::kRunning:
      return SUPERVISOR_RUNNING;
    case supervision::SupervisorState::kFault:
      return SUPERVISOR_FAULT;
    case supervision::SupervisorState::kStopping:
      return SUPERVISOR_STOPPING;
  }
  return SUPERVISOR_FAULT;
}

supervision::SupervisorState from_idl(servo::SupervisorState s) {
  switch (s) {
    case SUPERVISOR_IDLE:
      return supervision::SupervisorState::kIdle;
    case SUPERVISOR_ARMED:
      return supervision::SupervisorState::kArmed;
    case SUPERVISOR_RUNNING:
      return supervision::SupervisorState::kRunning;
    case SUPERVISOR_FAULT:
      return supervision::SupervisorState::kFault;
    case SUPERVISOR_STOPPING:
      return supervision::SupervisorState::kStopping;
  }
  return supervision::SupervisorState::kFault;
}

supervision::OperatorAction from_idl(servo::OperatorAction a) {
  switch (a) {
    case OPERATOR_ARM:
      return supervision::OperatorAction::kArm;
    case OPERATOR_START:
      return supervision::OperatorAction::kStart;
    case OPERATOR_DISARM:
      return supervision::OperatorAction::kDisarm;
    case OPERATOR_STOP:
      return supervision::OperatorAction::kStop;
    case OPERATOR_COAST:
      return supervision::OperatorAction::kCoast;
    case OPERATOR_RESET_FAULT:
      return supervision::OperatorAction::kResetFault;
    case OPERATOR_SWITCH_CONTROLLER:
      return supervision::OperatorAction::kSwitchController;
    default:
      return supervision::OperatorAction::kNone;
  }
}

servo::SupervisorStatus to_idl(const components::SupervisorStatusSample& s) {
  const supervision::SupervisorStatusSnapshot& snap = s.snapshot;
  servo::SupervisorStatus m;
  m.cycle(snap.cycle);
  m.time_s(snap.time_s);
  m.state(to_idl(s.announced_state));
  m.active_controller(std::string(s.announced_controller.view()));
  m.current_limit_hits(static_cast<uint32_t>(snap.current_limit_hits));
  m.speed_limit_hits(static_cast<uint32_t>(snap.speed_limit_hits));
  m.rejected_samples(static_cast<uint32_t>(snap.rejected_samples));
  m.trips(static_cast<uint32_t>(snap.trips));
  m.switches(static_cast<uint32_t>(snap.switches));
  m.fault_reason(std::string(snap.fault_reason));
  m.fallback_available(snap.fallback_available);
  m.observer_available(snap.observer_available);
  m.operator_result(std::string(snap.operator_result));
  m.deadline_misses(s.deadline_misses);
  m.latency_min_us(s.latency_min_us);
  m.latency_median_us(s.latency_median_us);
  m.latency_p99_us(s.latency_p99_us);
  m.latency_max_us(s.latency_max_us);
  return m;
}

components::EstimateSample to_sample(const servo::DisturbanceEstimate& m) {
  components::EstimateSample e;
  e.cycle = m.cycle();
  e.time_s = m.time_s();
  e.z = {m.z1(), m.z2(), m.z3(), m.z4(), m.z5()};
  e.compensation_current = m.compensation_current();
  return e;
}

components::ReferenceMessage to_sample(const servo::Reference& m) {
  return components::ReferenceMessage{m.cycle(), m.time_s(), from_idl(m)};
}

components::ControllerOutputSample to_sample(const servo::ControllerOutput& m) {
  components::ControllerOutputSample o;
  o.cycle = m.cycle();
  o.time_s = m.time_s();
  o.controller_id = supervision::ControllerId(
      std::string_view(m.controller_id().c_str(), m.controller_id().size()));
  o.outputs = from_idl(m);
  o.valid = m.valid();
  return o;
}

components::DriveCommandSample to_sample(const servo::DriveCommand& m) {
  components::DriveCommandSample c;
  c.cycle = m.cycle();
  c.time_s = m.time_s();
  c.current_command = m.current_command();
  c.enable = m.enable();
  c.current_mode = m.mode() == servo::DRIVE_CURRENT;
  return c;
}

components::SupervisorStatusSample to_sample(const servo::SupervisorStatus& m) {
  components::SupervisorStatusSample s;
  s.snapshot.cycle = m.cycle();
  s.snapshot.time_s = m.time_s();
  s.announced_state = from_idl(m.state());
  s.announced_controller = supervision::ControllerId(
      std::string_view(m.active_controller().c_str(), m.active_controller().size()));
  s.deadline_misses = m.deadline_misses();
  return s;
}

}  // namespace servo::wire
