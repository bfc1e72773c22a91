#pragma once
#include <array>
#include <cstdint>

#include "components/cycle_samples.h"
#include "components/supervisor_component.h"
#include "supervision/drive_status.h"
#include "supervision/supervisor_inputs.h"

namespace servo::components {

// What RigState(k) tells the supervisor: the loop's fields and the drive's
// own report, whether it came over DDS (servo-supervisor) or from the rig
// in the same process (servo-node).
struct RigReport {
  double motor_speed = 0.0;    // rad/s
  double load_position = 0.0;  // rad
  std::uint32_t deadline_misses = 0;
  double command_latency_us = 0.0;  // release to command, 0: none (lockstep)
  supervision::DriveStatus drive;   // the drive's own report (present or not, it is this cycle's)
};

// RigReport of a rig in the same process: its sample, its drive side and
// the real-time loop's timing.
RigReport rig_report(const RigSample& sample, const supervision::DriveStatus& drive,
                     std::uint32_t deadline_misses, double command_latency_us);

// The samples the supervisor holds for cycle k, whoever gathered them.
struct SupervisorSamples {
  std::uint64_t cycle = 0;
  const RigReport* rig = nullptr;  // RigState(k); nullptr: missing
  // Each controller's newest output (nullptr: none), and whether it came
  // from a process that replaced the one before it.
  std::array<const ControllerOutputSample*, supervision::kMaxControllers> outputs{};
  std::array<bool, supervision::kMaxControllers> restarted{};
  const std::uint64_t* observer_cycle = nullptr;  // the newest estimate's; nullptr: none yet
  supervision::OperatorRequest request;
};

// The one mapping from those samples to the supervisor's inputs, shared by
// servo-supervisor and servo-node so both decide on the same fields. Pure;
// allocates nothing.
SupervisorCycleInputs supervisor_cycle_inputs(const SupervisorSamples& samples);

}  // namespace servo::components
