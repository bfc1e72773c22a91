#pragma once
#include <array>

#include "components/control_cycle.h"
#include "control/cascade_controller.h"
#include "control/drive_limiter.h"
#include "control/rig_simulator.h"
#include "experiment/experiment_config.h"
#include "experiment/trace_row.h"

namespace servo::experiment {

// Everything the loop exchanged in one cycle, as the services publish it:
// RigState, DisturbanceEstimate, Reference, ControllerOutput, DriveCommand.
struct CycleSamples {
  RigSample rig;
  std::array<double, 5> estimate{};   // z1..z5
  double compensation_current = 0.0;  // -z5/b0
  ReferenceSample reference;
  ControlOutputs controller;
  double drive_current = 0.0;  // after the supervisor's limits
  bool fault = false;
};

// The whole closed loop composed in one process, one cycle at a time, in the
// order the services run it over DDS: the rig samples, the controller and
// the observer compute as servo-node's cycle does (components::ControlCycle,
// the one definition of that order: the estimate of this cycle or of the
// last one, as the observer's compensation_delay_cycles says), the limiter
// (the supervisor's stand-in: no states, no watchdog) bounds the command
// and trips on sustained overspeed, and the rig applies it for one period.
class ClosedLoopRun {
 public:
  ClosedLoopRun(const ExperimentConfig& e, const CascadeParameters& controller);

  bool done() const { return rig_.cycle() >= static_cast<unsigned long long>(cycles_); }
  TraceRow step();
  // The samples of the cycle step() just ran.
  const CycleSamples& last_cycle() const { return last_; }
  bool tripped() const { return tripped_; }
  const DriveLimiter& limiter() const { return limiter_; }

 private:
  const ExperimentConfig& e_;
  RigSimulator rig_;
  components::ControlCycle control_;
  components::ControlCycleOutputs control_out_;
  DriveLimiter limiter_;
  long cycles_;
  bool tripped_ = false;
  CycleSamples last_;
};

// Runs one controller through the whole experiment.
Trace run_closed_loop(const ExperimentConfig& e, const CascadeParameters& controller);

// The initial rig state: at rest at the reference's start when asked.
PlantState initial_state(const ExperimentConfig& e);

}  // namespace servo::experiment
