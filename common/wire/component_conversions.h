// The components' samples (common/components/cycle_samples.h, rig.h) to and
// from the generated IDL messages. One mapping for the service mains,
// servo-node's publisher and the tests; SI units throughout.
#pragma once
#include <string>

#include "components/cycle_samples.h"
#include "components/rig.h"
#include "idl/ControllerOutput.h"
#include "idl/DisturbanceEstimate.h"
#include "idl/DriveCommand.h"
#include "idl/OperatorCommand.h"
#include "idl/Reference.h"
#include "idl/RigState.h"
#include "idl/SupervisorStatus.h"
#include "supervision/supervisor_inputs.h"

namespace servo::wire {

// RigState: the sample, what the drive side reports, and the real-time
// loop's timing (0 in lockstep). RigState carries the first part of
// DriveStatus; the CiA 402 detail stays with the rig.
servo::RigState to_idl(const RigSample& sample, const supervision::DriveStatus& drive,
                       std::uint32_t deadline_misses, double command_latency_us);
// The drive side's status as a RigState carries it (present set; the CiA 402
// detail unknown): what the per-process supervisor judges.
supervision::DriveStatus drive_status_of(const servo::RigState& message);
servo::DisturbanceEstimate to_idl(const components::EstimateSample& estimate);
servo::Reference to_idl(const components::ReferenceMessage& reference);
servo::ControllerOutput to_idl(const components::ControllerOutputSample& output);
servo::DriveCommand to_idl(const components::DriveCommandSample& command);
servo::SupervisorStatus to_idl(const components::SupervisorStatusSample& status);

components::EstimateSample to_sample(const servo::DisturbanceEstimate& message);
components::ReferenceMessage to_sample(const servo::Reference& message);
components::ControllerOutputSample to_sample(const servo::ControllerOutput& message);
components::DriveCommandSample to_sample(const servo::DriveCommand& message);
// What a controller needs of the status: cycle, announced state and
// controller (the counters are not carried back).
components::SupervisorStatusSample to_sample(const servo::SupervisorStatus& message);

supervision::SupervisorState from_idl(servo::SupervisorState state);
servo::SupervisorState to_idl(supervision::SupervisorState state);
// kNone for a value outside the IDL enum (a newer or corrupt sender): the supervisor ignores it.
supervision::OperatorAction from_idl(servo::OperatorAction action);

}  // namespace servo::wire
