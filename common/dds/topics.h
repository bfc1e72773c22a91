#pragma once
#include <string>
#include <string_view>

// Topic names shared by every service, and used unchanged as the MCAP
// channel topics of traces. Each topic carries the IDL type named beside it.
namespace servo::dds::topics {

inline constexpr char kRigState[] = "servo/rig/state";                     // servo::RigState
inline constexpr char kDriveCommand[] = "servo/rig/command";               // servo::DriveCommand
inline constexpr char kDisturbanceEstimate[] = "servo/observer/estimate";  // DisturbanceEstimate
inline constexpr char kReference[] = "servo/reference";                    // servo::Reference
inline constexpr char kSupervisorStatus[] = "servo/supervisor/status";     // SupervisorStatus
inline constexpr char kOperatorCommand[] = "servo/operator/command";       // OperatorCommand
inline constexpr char kServiceStatus[] = "servo/service/status";           // ServiceStatus
// servo::ControllerOutput, one topic a controller: "servo/controller/<id>/output".
inline constexpr char kControllerOutputPrefix[] = "servo/controller/";
inline constexpr char kControllerOutputSuffix[] = "/output";

inline std::string controller_output(std::string_view controller_id) {
  std::string topic(kControllerOutputPrefix);
  topic.append(controller_id);
  topic.append(kControllerOutputSuffix);
  return topic;
}

// The controller id of a "servo/controller/<id>/output" topic; empty for any other topic.
inline std::string_view controller_of_output(std::string_view topic) {
  const std::string_view prefix(kControllerOutputPrefix);
  const std::string_view suffix(kControllerOutputSuffix);
  if (topic.size() <= prefix.size() + suffix.size() || topic.substr(0, prefix.size()) != prefix ||
      topic.substr(topic.size() - suffix.size()) != suffix) {
    return {};
  }
  const std::string_view id =
      topic.substr(prefix.size(), topic.size() - prefix.size() - suffix.size());
  return id.find('/') == std::string_view::npos ? id : std::string_view{};
}

}  // namespace servo::dds::topics
