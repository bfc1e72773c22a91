#include "experiment/open_loop_runs.h"

#include "control/characteristic_model.h"
#include "control/characteristic_model_output.h"
#include "control/drive_limiter.h"
#include "control/feso_compensation.h"
#include "control/pi_speed.h"
#include "control/rig_simulator.h"

namespace servo::experiment {

Trace run_modeling(const ExperimentConfig& e, bool compensate) {
  const ModelingSetup& m = e.modeling;
  RigSimulator rig(e.truth, e.disturbances, e.base_period, e.observer.b0);
  rig.reset(PlantState{});
  FesoCompensation observer(e.observer);
  observer.reset(0.0);
  PiSpeedLoop speed_loop(m.speed_loop);
  CharacteristicModel model(m.model);
  DriveLimiter limiter(e.limits);
  const double ps = m.units.position_scale;
  const double ss = m.units.speed_scale;
  model.reset(0.0, 0.0, 0.0);
  CharacteristicModelOutput free_run;
  free_run.reset(0.0, 0.0);
  Trace trace;
  trace.reserve(static_cast<size_t>(e.cycles()));
  double prediction_error = 0.0, output_error = 0.0;
  for (long k = 0; k < e.cycles(); ++k) {
    const RigSample s = rig.sample();
    const double observed =
        observer.on_sample(s.measured.load_position, s.measured_current, e.base_period, k > 0);
    const double speed_command = m.speed_input.at(s.time).position;
    if (k % m.period_cycles == 0) {
      output_error = s.measured.load_position * ps - free_run.output();
      prediction_error = model.update(s.measured.load_position * ps, 0.0);
      model.set_input(speed_command * ss);
      free_run.advance(model.theta(), speed_command * ss);
    }
    const double compensation = compensate ? observed : 0.0;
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
    r.disturbance_estimate = observer.observer().disturbance();
    r.lumped_disturbance = s.lumped_disturbance;
    r.disturbance_torque = s.disturbance_torque;
    r.rho1 = model.theta()(0);
    r.rho2 = model.theta()(1);
    r.sigma0 = model.theta()(2);
    r.prediction_error = prediction_error;
    r.model_output_error = output_error;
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
