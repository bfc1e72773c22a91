#pragma once
#include <array>

#include "components/cycle_samples.h"
#include "components/rig.h"
#include "components/supervisor_events.h"
#include "control/reference.h"
#include "runtime/latency_statistics.h"
#include "supervision/supervisor_core.h"

namespace servo::components {

// What the supervisor has for cycle k.
struct SupervisorCycleInputs {
  std::uint64_t cycle = 0;
  bool rig_present = false;    // RigState(k) arrived
  double motor_speed = 0.0;    // rad/s, of RigState(k) (ignored when absent)
  double load_position = 0.0;  // rad, of RigState(k): where an operator's run starts
  std::uint32_t rig_deadline_misses = 0;
  double command_latency_us = 0.0;  // RigState's release-to-command latency, 0: none
  // The newest output of each controller (indexed like the system's list),
  // nullptr when none: only those stamped k count.
  std::array<const ControllerOutputSample*, supervision::kMaxControllers> outputs{};
  // Controller i's output of k comes from a process that replaced the one
  // before it (supervision::ControllerSampleInput::restarted).
  std::array<bool, supervision::kMaxControllers> restarted{};
  // The newest observer estimate held (present) and its cycle: fresh when
  // of k or k - 1.
  bool observer_present = false;
  std::uint64_t observer_cycle = 0;
  // The drive's own report: the rig's quick stop (RigState), or a CAN
  // drive's state.
  supervision::DriveStatus drive;
  supervision::OperatorRequest request;
};

struct SupervisorCycleOutputs {
  DriveCommandSample command;
  SupervisorStatusSample status;
  ReferenceMessage next_reference;  // Reference(k + 1), out with the decision
  supervision::SupervisorDecision decision;
  SupervisorEvents events;  // what the decision did, for the log
};

// servo-supervisor's cycle: the reference (a function of time, so
// Reference(k + 1) goes out with the decision of k and the controllers have
// it before RigState(k + 1)), the core's decision (active controller,
// limits, watchdog, trips), the DriveCommand and the status.
class SupervisorComponent {
 public:
  SupervisorComponent(const supervision::SupervisorConfig& config,
                      const ReferenceProfile& reference, double period);

  // Reference(k) normally went out with the decision of k - 1. When it did
  // not (the first cycle, or after a gap), it is due now, before the
  // controllers' outputs of k are awaited: true, and `out` holds it.
  bool reference_due(std::uint64_t cycle, ReferenceMessage& out) const;
  void step(const SupervisorCycleInputs& in, SupervisorCycleOutputs& out);

  const supervision::SupervisorCore& core() const { return core_; }
  // Who drives the cycle being decided next, and the fallback (-1: none):
  // the only controllers worth waiting for in real time.
  int driving() const { return driving_; }
  int fallback() const { return fallback_; }

 private:
  ReferenceMessage reference_at(std::uint64_t cycle) const;

  supervision::SupervisorCore core_;
  ReferenceProfile reference_;
  double period_;
  int driving_ = 0;
  int fallback_ = -1;
  std::uint64_t next_reference_cycle_ = ~std::uint64_t{0};
  // The cycle the current run started at: the reference is a function of
  // the run's time, so an operator's start begins the experiment at t = 0.
  std::uint64_t run_origin_ = 0;
  // The run's reference is shifted to start where the load is (x_d(0) at the
  // load's position when the start was decided): a run started after an
  // earlier one does not step the position by the distance the load moved.
  double run_position_offset_ = 0.0;
  runtime::LatencyStatistics latency_;
  runtime::LatencyStatistics::Summary timing_{};
  std::uint32_t deadline_misses_ = 0;
};

}  // namespace servo::components
