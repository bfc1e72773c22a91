#pragma once
#include <string>
#include <string_view>
#include <vector>

#include "idl/ControllerOutput.h"
#include "idl/DisturbanceEstimate.h"
#include "idl/DriveCommand.h"
#include "idl/OperatorCommand.h"
#include "idl/Reference.h"
#include "idl/RigState.h"
#include "idl/ServiceStatus.h"
#include "idl/SupervisorStatus.h"

// How servoctl prints messages: pure functions of the samples.
namespace servo::servoctl {

// A double in its shortest round-trip form ("0.001", "-1.5e-09", "nan", "inf").
std::string format_double(double value);
// A string as a logfmt value: as is when it is non-empty and has no space, '=',
// '"', '\\' or control character; otherwise quoted, with \" \\ \n \t \xNN escapes.
std::string quote_if_needed(std::string_view text);

// One sample as one line of field=value pairs in IDL field order, no newline.
std::string to_line(const RigState& s);
std::string to_line(const DriveCommand& s);
std::string to_line(const DisturbanceEstimate& s);
std::string to_line(const Reference& s);
std::string to_line(const SupervisorStatus& s);
std::string to_line(const OperatorCommand& s);
std::string to_line(const ServiceStatus& s);
std::string to_line(const ControllerOutput& s);

// The status block `servoctl status` prints, ending with a newline:
//   supervisor status at cycle 1234 (t = 1.234 s)
//     state              RUNNING
//     active controller  pid
//     ...
std::string status_block(const SupervisorStatus& s);

// The table `servoctl list` prints: a header and one row a service, sorted by name.
std::string service_table(std::vector<ServiceStatus> services);

}  // namespace servo::servoctl
