// Conversions between the plain structs of common/control and common/experiment and the
// generated IDL messages (fastddsgen classes with accessors `cycle(value)` / `cycle()`).
//
// Field mapping is one to one and in SI units throughout. What the IDL does not carry
// (ControlOutputs::prediction_error) comes back as 0; fixed-size strings (string<32>) hold at
// most 32 characters and longer ids are cut, so callers validate ids first (TraceSession does).
#pragma once

#include <array>
#include <cstdint>
#include <string_view>

#include "control/cascade_controller.h"
#include "control/drive_limiter.h"
#include "control/reference.h"
#include "control/rig_simulator.h"
#include "idl/ControllerOutput.h"
#include "idl/DisturbanceEstimate.h"
#include "idl/DriveCommand.h"
#include "idl/Reference.h"
#include "idl/RigState.h"
#include "idl/SupervisorStatus.h"

namespace servo::wire {

// ---- to IDL ----
// A simulated sample: the simulator knows the truth, so truth_valid is true and the true
// disturbances are the sample's disturbance_torque and lumped_disturbance. safe_stop_latched is
// false and drive_fault_reason empty: the rig service sets them from its QuickStop.
servo::RigState to_idl(const RigSample& sample, std::uint32_t rejected_commands = 0);
// z = z1..z5 of the FESO, compensation = -z5/b0.
servo::DisturbanceEstimate to_idl(std::uint64_t cycle, double time_s,
                                  const std::array<double, 5>& z, double compensation_current);
servo::Reference to_idl(std::uint64_t cycle, double time_s, const ReferenceSample& reference);
// valid = true.
servo::ControllerOutput to_idl(std::uint64_t cycle, double time_s, std::string_view controller_id,
                               const ControlOutputs& outputs);
// mode DRIVE_CURRENT when enabled, DRIVE_DISABLED otherwise.
servo::DriveCommand to_idl(std::uint64_t cycle, double time_s, double current_command, bool enable);
// The protection counters of a DriveLimiter; latencies, switches and deadline misses are 0 (an
// in-process run has none), trips is 1 in SUPERVISOR_FAULT; fallback_available and
// observer_available are false and operator_result empty (nothing judges them in process).
servo::SupervisorStatus to_idl(std::uint64_t cycle, double time_s, servo::SupervisorState state,
                               std::string_view active_controller, const LimitCounters& counters,
                               std::string_view fault_reason = {});

// ---- from IDL ----
struct ObserverEstimate {
  std::array<double, 5> z{};  // z1..z5
  double compensation_current = 0.0;
  bool operator==(const ObserverEstimate& other) const {
    return z == other.z && compensation_current == other.compensation_current;
  }
};

struct DriveRequest {
  double current_command = 0.0;  // A
  bool enable = false;
  // The current a drive may apply: the command when enabled in current mode, 0 otherwise.
  double applied_current() const { return enable ? current_command : 0.0; }
  bool operator==(const DriveRequest& other) const {
    return current_command == other.current_command && enable == other.enable;
  }
};

// The truth fields are copied only when truth_valid (zero otherwise); rejected_commands is
// dropped (RigSample has no such field).
RigSample from_idl(const servo::RigState& message);
// The measured plant state alone.
PlantState to_plant_state(const servo::RigState& message);
ReferenceSample from_idl(const servo::Reference& message);
ControlOutputs from_idl(const servo::ControllerOutput& message);
ObserverEstimate from_idl(const servo::DisturbanceEstimate& message);
// enable is true only with mode DRIVE_CURRENT and the enable flag both set.
DriveRequest from_idl(const servo::DriveCommand& message);

}  // namespace servo::wire
