#pragma once
#include <string>
#include <vector>

#include "components/supervisor_events.h"
#include "idl/OperatorCommand.h"
#include "supervision/supervisor_core.h"

namespace servo::service {

// What the supervisor tells the log: operator commands as they arrive, and
// of each decision what it did (components::SupervisorEvents: the switch
// and its cause, the fault it entered, the run's end, the controlled stop,
// the operator's outcome). Shared by servo-supervisor and servo-node, so
// both say the same. It keeps its own copy of the controller ids: the node
// logs from its publisher thread, away from the core the control thread
// steps.
class SupervisorLog {
 public:
  SupervisorLog(std::string program, const supervision::SupervisorCore& core);

  void operator_command(const servo::OperatorCommand& command, unsigned long long cycle);
  // The events of the decision of `cycle`; `status` is the status it
  // published (the fault's reason, the stop's state and speed).
  void decision(const components::SupervisorEvents& events,
                const supervision::SupervisorStatusSnapshot& status, unsigned long long cycle);

 private:
  const char* id_of(int controller) const;

  std::string program_;
  std::vector<supervision::ControllerId> ids_;
};

}  // namespace servo::service
