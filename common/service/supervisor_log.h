#pragma once
#include <string>

#include "idl/OperatorCommand.h"
#include "supervision/supervisor_core.h"

namespace servo::service {

// What the supervisor tells the log: operator commands as they arrive, and
// of each decision the switches and the fault it entered. Shared by
// servo-supervisor and servo-node, so both say the same.
class SupervisorLog {
 public:
  SupervisorLog(std::string program, const supervision::SupervisorCore& core)
      : program_(std::move(program)), core_(core) {}

  void operator_command(const servo::OperatorCommand& command, unsigned long long cycle);
  void decision(const supervision::SupervisorDecision& d, unsigned long long cycle);

 private:
  std::string program_;
  const supervision::SupervisorCore& core_;
  unsigned long switches_logged_ = 0;
};

}  // namespace servo::service
