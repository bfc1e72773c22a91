#include "service/supervisor_log.h"

#include <spdlog/spdlog.h>

#include "wire/enum_names.h"

namespace servo::service {

SupervisorLog::SupervisorLog(std::string program, const supervision::SupervisorCore& core)
    : program_(std::move(program)) {
  for (int i = 0; i < core.controller_count(); ++i) ids_.push_back(core.controller_id(i));
}

const char* SupervisorLog::id_of(int controller) const {
  return controller >= 0 && controller < static_cast<int>(ids_.size())
             ? ids_[static_cast<std::size_t>(controller)].c_str()
             : "?";
}

void SupervisorLog::operator_command(const servo::OperatorCommand& op, unsigned long long cycle) {
  const std::string controller = op.controller_id().to_string();
  spdlog::info("{}: operator {}{}{} at cycle {}", program_, wire::name_of(op.action()),
               controller.empty() ? "" : " ", controller, cycle);
}

void SupervisorLog::decision(const components::SupervisorEvents& e,
                             const supervision::SupervisorStatusSnapshot& status,
                             unsigned long long cycle) {
  if (e.switch_scheduled) {
    const supervision::SwitchRecord& s = e.switch_record;
    spdlog::info("{}: switch at cycle {}: {} -> {} ({})", program_, s.cycle, id_of(s.from),
                 id_of(s.to), supervision::to_string(s.cause));
  }
  if (e.fault_entered)
    spdlog::error("{}: FAULT at cycle {}: {}", program_, cycle, status.fault_reason);
  if (e.run_ended) spdlog::info("{}: run ended at cycle {}: stopping", program_, cycle);
  if (e.stop_started)
    spdlog::info("{}: controlled stop at cycle {}: {} from {:.1f} rad/s", program_, cycle,
                 supervision::to_string(status.state), status.stop_ramp_speed);
  if (e.stop_ended)
    spdlog::info("{}: stop ended at cycle {}: {}, drive disabled{}", program_, cycle,
                 supervision::to_string(status.state),
                 e.stop_stood_still ? " at standstill" : " on the stop's time bound");
  if (e.operator_outcome != supervision::OperatorOutcome::kNone)
    spdlog::info("{}: operator request at cycle {}: {}", program_, cycle,
                 supervision::to_string(e.operator_outcome));
}

}  // namespace servo::service
