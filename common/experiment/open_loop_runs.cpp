#include "experiment/open_loop_runs.h"

#include "control/characteristic_model.h"
#include "control/drive_limiter.h"
#include "control/feso.h"
#include "control/pi_speed.h"
#include "control/rig_simulator.h"

namespace servo::experiment {

Trace run_modeling(const ExperimentConfig& e, bool compensate) {
  const ModelingSetup& m = e.modeling;
  RigSimulator rig(e.truth, e.disturbances, e.base_period, e.observer.b0);
  rig.reset(PlantState{});
  Feso observer(e.observer);
  observer.reset(0.0);
  PiSpeedLoop speed_loop(m.speed_loop);
  CharacteristicModel model(m.model);
  DriveLimiter limiter(e.limits);
  const double ps = m.units.position_scale;
  const double ss = m.units.speed_scale;
  model.reset(0.0, 0.0, 0.0);
  Trace trace;
  trace.reserve(static_cast<size_t>(e.cycles()));
  double prediction_error = 0.0;
  for (long k = 0; k < e.cycles(); ++k) {
    const RigSample s = rig.sample();
    if (k > 0) observer.step(s.measured.load_position, s.measured_current, e.base_period);
    const double speed_command = m.speed_input.at(s.time).position;
    if (k % m.period_cycles == 0) {
      prediction_error = model.update(s.measured.load_position * ps, 0.0);
      model.set_input(speed_command * ss);
    }
    const double compensation = compensate ? observer.compensation_current() : 0.0;
    const double raw =
        speed_loop.step(speed_command, s.measured.motor_speed, e.base_period) + compensation;
    const double current = limiter.limit(raw, s.measured.motor_speed, e.base_period);
    rig.apply(current);

    TraceRow r;
    r.t = s.time;
    r.load_position = s.measured.load_position;
    r.motor_position = s.measured.motor_position;
    r.load_speed = s.measured.load_speed;
    r.motor_speed = s.measured.motor_speed;
    r.speed_command = speed_command;
    r.current_command = current;
    r.controller_current = raw;
    r.compensation_current = compensation;
    r.disturbance_estimate = observer.disturbance();
    r.lumped_disturbance = s.lumped_disturbance;
    r.disturbance_torque = s.disturbance_torque;
    r.rho1 = model.theta()(0);
    r.rho2 = model.theta()(1);
    r.sigma0 = model.theta()(2);
    r.prediction_error = prediction_error;
    trace.push_back(r);
  }
  return trace;
}

Trace run_open_loop_current(const ExperimentConfig& e) {
  RigSimulator rig(e.truth, e.disturbances, e.base_period, 0.0);
  rig.reset(PlantState{});
  DriveLimiter limiter(e.limits);
  Trace trace;
  trace.reserve(static_cast<size_t>(e.cycles()));
  for (long k = 0; k < e.cycles(); ++k) {
    const RigSample s = rig.sample();
    const double command = e.current_profile.at(s.time);
    const double current = limiter.limit(command, s.measured.motor_speed, e.base_period);
    rig.apply(current);
    TraceRow r;
    r.t = s.time;
    r.load_position = s.measured.load_position;
    r.motor_position = s.measured.motor_position;
    r.load_speed = s.measured.load_speed;
    r.motor_speed = s.measured.motor_speed;
    r.current_command = current;
    r.controller_current = command;
    r.lumped_disturbance = s.lumped_disturbance;
    r.disturbance_torque = s.disturbance_torque;
    trace.push_back(r);
  }
  return trace;
}

}  // namespace servo::experiment
