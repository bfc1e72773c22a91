#include "experiment/closed_loop_run.h"

namespace servo::experiment {

PlantState initial_state(const ExperimentConfig& e) {
  PlantState s;
  if (e.start_at_reference && e.kind == ExperimentConfig::Kind::kClosedLoop) {
    // A step starts from where the reference was before the step.
    const bool step = e.reference.kind == ReferenceProfile::Kind::kStep;
    s.load_position = step ? e.reference.offset : e.reference.at(0.0).position;
    s.motor_position = e.truth.gear_ratio * s.load_position;
  }
  return s;
}

namespace {

// The in-process run steps every cycle in order: the observer never sees a
// gap to restart on.
constexpr long kNoGapReset = 1;

std::vector<components::ControllerComponent> one_controller(const CascadeParameters& controller,
                                                            double period) {
  std::vector<components::ControllerComponent> controllers;
  controllers.emplace_back(controller, period);
  return controllers;
}

}  // namespace

ClosedLoopRun::ClosedLoopRun(const ExperimentConfig& e, const CascadeParameters& controller)
    : e_(e),
      rig_(e.truth, e.disturbances, e.base_period, e.observer.b0),
      control_(components::ObserverComponent(e.observer, e.base_period, kNoGapReset),
               one_controller(controller, e.base_period), e.observer.compensation_delay_cycles),
      limiter_(e.limits),
      cycles_(e.cycles()) {
  // The observer and the controller seed themselves from what the rig
  // measures at cycle 0, as the services do: the same as `start` unless the
  // rig quantizes or delays its measurement.
  rig_.reset(initial_state(e));
}

TraceRow ClosedLoopRun::step() {
  const RigSample s = rig_.sample();
  // The reference is a function of the rig's time, as the supervisor's is.
  const components::ReferenceMessage reference{s.cycle, s.time, e_.reference.at(s.time)};
  // No supervisor: the one controller drives every cycle.
  control_.step(s, reference, nullptr, control_out_);
  const ReferenceSample& r = reference.value;
  const ControlOutputs& out = control_out_.outputs[0].outputs;
  const components::EstimateSample& estimate = control_out_.estimate;

  double current = limiter_.limit(out.current_command, s.measured.motor_speed, e_.base_period);
  if (limiter_.overspeed_time() > e_.overspeed_trip_time) tripped_ = true;
  if (tripped_) current = 0.0;
  rig_.apply(current);
  last_.rig = s;
  last_.estimate = estimate.z;
  last_.compensation_current = estimate.compensation_current;
  last_.reference = r;
  last_.controller = out;
  last_.drive_current = current;
  last_.fault = tripped_;

  TraceRow row;
  row.t = s.time;
  row.reference = r.position;
  row.load_position = s.measured.load_position;
  row.motor_position = s.measured.motor_position;
  row.load_speed = s.measured.load_speed;
  row.motor_speed = s.measured.motor_speed;
  row.speed_command = out.speed_command;
  row.current_command = current;
  row.error = out.position_error;
  row.disturbance_estimate = estimate.z[4];  // z5, the lumped disturbance
  row.lumped_disturbance = s.lumped_disturbance;
  row.compensation_current = out.compensation_current;
  row.controller_current = out.current_command;
  row.disturbance_torque = s.disturbance_torque;
  row.rho1 = out.rho1;
  row.rho2 = out.rho2;
  row.sigma0 = out.sigma0;
  row.epsilon = out.epsilon;
  row.varsigma = out.varsigma;
  row.prediction_error = out.prediction_error;
  row.fault = tripped_ ? 1 : 0;
  return row;
}

Trace run_closed_loop(const ExperimentConfig& e, const CascadeParameters& controller) {
  ClosedLoopRun run(e, controller);
  Trace trace;
  trace.reserve(static_cast<size_t>(e.cycles()));
  while (!run.done()) trace.push_back(run.step());
  return trace;
}

}  // namespace servo::experiment
