#include "wire/control_conversions.h"

namespace servo::wire {

servo::RigState to_idl(const RigSample& sample, std::uint32_t rejected_commands) {
  servo::RigState message;
  message.cycle(sample.cycle);
  message.time_s(sample.time);
  message.motor_position(sample.measured.motor_position);
  message.motor_speed(sample.measured.motor_speed);
  message.load_position(sample.measured.load_position);
  message.load_speed(sample.measured.load_speed);
  message.measured_current(sample.measured_current);
  message.truth_valid(true);
  message.true_disturbance_torque(sample.disturbance_torque);
  message.true_lumped_disturbance(sample.lumped_disturbance);
  message.rejected_commands(rejected_commands);
  message.safe_stop_latched(false);
  return message;
}

servo::DisturbanceEstimate to_idl(std::uint64_t cycle, double time_s,
                                  const std::array<double, 5>& z, double compensation_current) {
  servo::DisturbanceEstimate message;
  message.cycle(cycle);
  message.time_s(time_s);
  message.z1(z[0]);
  message.z2(z[1]);
  message.z3(z[2]);
  message.z4(z[3]);
  message.z5(z[4]);
  message.compensation_current(compensation_current);
  return message;
}

servo::Reference to_idl(std::uint64_t cycle, double time_s, const ReferenceSample& reference) {
  servo::Reference message;
  message.cycle(cycle);
  message.time_s(time_s);
  message.position(reference.position);
  message.velocity(reference.velocity);
  message.acceleration(reference.acceleration);
  return message;
}

servo::ControllerOutput to_idl(std::uint64_t cycle, double time_s, std::string_view controller_id,
                               const ControlOutputs& outputs) {
  servo::ControllerOutput message;
  message.cycle(cycle);
  message.time_s(time_s);
  message.controller_id().assign(controller_id.data(), controller_id.size());
  message.speed_command(outputs.speed_command);
  message.current_command(outputs.current_command);
  message.position_error(outputs.position_error);
  message.epsilon(outputs.epsilon);
  message.varsigma(outputs.varsigma);
  message.rho1(outputs.rho1);
  message.rho2(outputs.rho2);
  message.sigma0(outputs.sigma0);
  message.compensation_current(outputs.compensation_current);
  message.valid(true);
  return message;
}

servo::DriveCommand to_idl(std::uint64_t cycle, double time_s, double current_command,
                           bool enable) {
  servo::DriveCommand message;
  message.cycle(cycle);
  message.time_s(time_s);
  message.current_command(current_command);
  message.enable(enable);
  message.mode(enable ? servo::DRIVE_CURRENT : servo::DRIVE_DISABLED);
  return message;
}

servo::SupervisorStatus to_idl(std::uint64_t cycle, double time_s, servo::SupervisorState state,
                               std::string_view active_controller, const LimitCounters& counters,
                               std::string_view fault_reason) {
  servo::SupervisorStatus message;
  message.cycle(cycle);
  message.time_s(time_s);
  message.state(state);
  message.active_controller().assign(active_controller.data(), active_controller.size());
  message.current_limit_hits(static_cast<std::uint32_t>(counters.current_limit_hits));
  message.speed_limit_hits(static_cast<std::uint32_t>(counters.speed_limit_hits));
  message.rejected_samples(static_cast<std::uint32_t>(counters.rejected));
  message.trips(state == servo::SUPERVISOR_FAULT ? 1u : 0u);
  message.switches(0);
  message.fault_reason().assign(fault_reason.data(), fault_reason.size());
  message.deadline_misses(0);
  message.latency_min_us(0.0);
  message.latency_median_us(0.0);
  message.latency_p99_us(0.0);
  message.latency_max_us(0.0);
  // An in-process run has no watchdog: nothing judged, nothing reported.
  message.fallback_available(false);
  message.observer_available(false);
  return message;
}

PlantState to_plant_state(const servo::RigState& message) {
  PlantState state;
  state.motor_position = message.motor_position();
  state.motor_speed = message.motor_speed();
  state.load_position = message.load_position();
  state.load_speed = message.load_speed();
  return state;
}

RigSample from_idl(const servo::RigState& message) {
  RigSample sample;
  sample.cycle = message.cycle();
  sample.time = message.time_s();
  sample.measured = to_plant_state(message);
  sample.measured_current = message.measured_current();
  if (message.truth_valid()) {
    sample.disturbance_torque = message.true_disturbance_torque();
    sample.lumped_disturbance = message.true_lumped_disturbance();
  }
  return sample;
}

ReferenceSample from_idl(const servo::Reference& message) {
  ReferenceSample reference;
  reference.position = message.position();
  reference.velocity = message.velocity();
  reference.acceleration = message.acceleration();
  return reference;
}

ControlOutputs from_idl(const servo::ControllerOutput& message) {
  ControlOutputs outputs;
  outputs.speed_command = message.speed_command();
  outputs.current_command = message.current_command();
  outputs.compensation_current = message.compensation_current();
  outputs.position_error = message.position_error();
  outputs.epsilon = message.epsilon();
  outputs.varsigma = message.varsigma();
  outputs.rho1 = message.rho1();
  outputs.rho2 = message.rho2();
  outputs.sigma0 = message.sigma0();
  return outputs;
}

ObserverEstimate from_idl(const servo::DisturbanceEstimate& message) {
  ObserverEstimate estimate;
  estimate.z = {message.z1(), message.z2(), message.z3(), message.z4(), message.z5()};
  estimate.compensation_current = message.compensation_current();
  return estimate;
}

DriveRequest from_idl(const servo::DriveCommand& message) {
  DriveRequest request;
  request.current_command = message.current_command();
  request.enable = message.enable() && message.mode() == servo::DRIVE_CURRENT;
  return request;
}

}  // namespace servo::wire
