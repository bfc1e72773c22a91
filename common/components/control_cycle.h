#pragma once
#include <array>
#include <vector>

#include "components/controller_component.h"
#include "components/cycle_samples.h"
#include "components/observer_component.h"

namespace servo::components {

// What the control half of cycle k computed.
struct ControlCycleOutputs {
  EstimateSample estimate;  // the observer's, on RigState(k)
  std::array<ControllerOutputSample, supervision::kMaxControllers> outputs{};
  std::array<bool, supervision::kMaxControllers> output_present{};
};

// The control half of a cycle, written once for every loop that runs one
// in a process (servo-node's NodeCycle, servo-experiment's ClosedLoopRun):
// RigState(k) -> every controller (Reference(k), the estimate of k - 1, the
// status after k - 1) -> the observer on sample k. With a compensation
// delay of 0 the observer runs first and the controllers use the estimate
// of k. What then bounds and applies the command (the supervisor, or the
// in-process run's limiter) is the caller's. Pure: no DDS, clocks or I/O,
// and step() allocates nothing.
class ControlCycle {
 public:
  // compensation_delay_cycles is the observer file's: 0 or 1.
  ControlCycle(ObserverComponent observer, std::vector<ControllerComponent> controllers,
               int compensation_delay_cycles);

  // `status` is the supervisor's after k - 1; nullptr when there is none
  // (cycle 0, or a loop without a supervisor, whose controllers all drive).
  void step(const RigSample& rig, const ReferenceMessage& reference,
            const SupervisorStatusSample* status, ControlCycleOutputs& out);

  int controller_count() const { return static_cast<int>(controllers_.size()); }

 private:
  ObserverComponent observer_;
  std::vector<ControllerComponent> controllers_;
  bool estimate_first_ = false;
  bool have_previous_ = false;
  EstimateSample previous_estimate_;
};

}  // namespace servo::components
