#include "servoctl/operator_rules.h"

#include <algorithm>
#include <stdexcept>

#include "servoctl/text_format.h"
#include "wire/enum_names.h"

namespace servo::servoctl {

namespace {

std::string fault_text(const SupervisorStatus& s) {
  const std::string reason = s.fault_reason().to_string();
  return reason.empty() ? "the supervisor is in FAULT"
                        : "the supervisor is in FAULT (" + reason + ")";
}

std::string joined(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& i : items) out += (out.empty() ? "" : ", ") + i;
  return out;
}

}  // namespace

OperatorGoal goal_of(Command command, const std::string& controller_id, bool coast) {
  OperatorGoal g;
  switch (command) {
    case Command::kArm:
      g.action = OPERATOR_ARM;
      g.target_state = SUPERVISOR_ARMED;
      break;
    case Command::kStart:
      g.action = OPERATOR_START;
      g.target_state = SUPERVISOR_RUNNING;
      break;
    case Command::kStop:
      g.action = OPERATOR_STOP;
      g.target_state = SUPERVISOR_IDLE;
      break;
    case Command::kDisarm:
      g.action = coast ? OPERATOR_COAST : OPERATOR_DISARM;
      g.target_state = SUPERVISOR_IDLE;
      break;
    case Command::kReset:
      g.action = OPERATOR_RESET_FAULT;
      g.target_state = SUPERVISOR_IDLE;
      break;
    case Command::kSwitch:
      g.action = OPERATOR_SWITCH_CONTROLLER;
      g.controller_id = controller_id;
      g.switch_controller = true;
      break;
    default:
      throw std::invalid_argument(std::string("not an operator command: ") + command_name(command));
  }
  return g;
}

Precheck precheck(const OperatorGoal& goal, const SupervisorStatus& status,
                  const std::vector<std::string>& controllers) {
  const SupervisorState state = status.state();
  const std::string now = wire::name_of(state);
  auto refused = [](std::string why) { return Precheck{Verdict::kRefused, std::move(why)}; };
  auto done = [](std::string why) { return Precheck{Verdict::kAlreadyDone, std::move(why)}; };
  if (goal.switch_controller) {
    if (std::find(controllers.begin(), controllers.end(), goal.controller_id) == controllers.end())
      return refused("unknown controller '" + goal.controller_id +
                     "': the system's controllers are " + joined(controllers));
    if (status.active_controller().to_string() == goal.controller_id)
      return done("controller " + goal.controller_id + " is already active");
    return {};
  }
  if (state == goal.target_state) {
    if (goal.action == OPERATOR_RESET_FAULT)
      return done("no fault to reset: the supervisor is IDLE");
    return done("the supervisor is already " + now);
  }
  switch (goal.action) {
    case OPERATOR_ARM:
      if (state == SUPERVISOR_FAULT)
        return refused("arm refused: " + fault_text(status) + "; reset it first");
      if (state != SUPERVISOR_IDLE)
        return refused("arm refused: the supervisor is " + now + ", arm is accepted in IDLE only");
      return {};
    case OPERATOR_START:
      if (state == SUPERVISOR_FAULT)
        return refused("start refused: " + fault_text(status) + "; reset it first");
      if (state == SUPERVISOR_IDLE)
        return refused("start refused: the supervisor is IDLE; arm it first");
      return {};
    case OPERATOR_DISARM:
    case OPERATOR_STOP:
    case OPERATOR_COAST: {
      const char* what = goal.action == OPERATOR_STOP    ? "stop"
                         : goal.action == OPERATOR_COAST ? "disarm --coast"
                                                         : "disarm";
      if (state == SUPERVISOR_FAULT)
        return refused(std::string(what) + " refused: " + fault_text(status) +
                       "; use `servoctl reset`");
      return {};
    }
    case OPERATOR_RESET_FAULT:
      if (state != SUPERVISOR_FAULT)
        return refused("reset refused: no fault to reset, the supervisor is " + now);
      return {};
    default:
      return refused("unsupported operator action");
  }
}

bool effect_seen(const OperatorGoal& goal, const SupervisorStatus& status) {
  if (goal.switch_controller) return status.active_controller().to_string() == goal.controller_id;
  return status.state() == goal.target_state;
}

std::string describe_effect(const OperatorGoal& goal) {
  if (goal.switch_controller) return "controller " + goal.controller_id + " active";
  return wire::name_of(goal.target_state);
}

}  // namespace servo::servoctl
