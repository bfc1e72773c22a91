#pragma once

// Topic names shared by every service; each topic carries the IDL type of
// the same name.
namespace servo::dds::topics {

inline constexpr char kRigState[] = "servo/rig_state";
inline constexpr char kDriveCommand[] = "servo/drive_command";
inline constexpr char kDisturbanceEstimate[] = "servo/disturbance_estimate";
inline constexpr char kControllerOutput[] = "servo/controller_output";
inline constexpr char kReference[] = "servo/reference";
inline constexpr char kSupervisorStatus[] = "servo/supervisor_status";
inline constexpr char kOperatorCommand[] = "servo/operator_command";

}  // namespace servo::dds::topics
