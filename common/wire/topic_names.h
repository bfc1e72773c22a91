// The names a trace uses: the services' topics (dds/topics.h) as MCAP channel topics, and the
// fully scoped IDL type names as schema names.
#pragma once

#include "dds/topics.h"

namespace servo::wire::topics {
// The topics are those of the services: one list, in dds/topics.h.
using namespace servo::dds::topics;
}  // namespace servo::wire::topics

namespace servo::wire::type_names {

// Fully scoped IDL type names: the MCAP schema names and the keys of idl/schema_text.h.
inline constexpr char kRigState[] = "servo::RigState";
inline constexpr char kDriveCommand[] = "servo::DriveCommand";
inline constexpr char kDisturbanceEstimate[] = "servo::DisturbanceEstimate";
inline constexpr char kReference[] = "servo::Reference";
inline constexpr char kControllerOutput[] = "servo::ControllerOutput";
inline constexpr char kSupervisorStatus[] = "servo::SupervisorStatus";
inline constexpr char kOperatorCommand[] = "servo::OperatorCommand";

}  // namespace servo::wire::type_names
