#pragma once
#include "supervision/supervisor_decision.h"
#include "supervision/switch_log.h"

namespace servo::components {

// What one decision of the supervisor did, with its cause, as the
// supervisor's log tells it (service::SupervisorLog): both programs log
// from this record, so they say the same. Fixed size: servo-node's control
// thread copies it into the publisher's queue with the rest of the cycle.
struct SupervisorEvents {
  bool switch_scheduled = false;
  supervision::SwitchRecord switch_record;  // with switch_scheduled: its first cycle and cause
  bool fault_entered = false;
  bool run_ended = false;
  bool stop_started = false;  // the controlled stop began at this cycle
  bool stop_ended = false;    // it ended: the drive disabled from here
  bool stop_stood_still = false;
  supervision::OperatorOutcome operator_outcome = supervision::OperatorOutcome::kNone;
};

// The events of decision `d`; `log` is the core's switch log after it.
inline SupervisorEvents events_of(const supervision::SupervisorDecision& d,
                                  const supervision::SwitchLog& log) {
  SupervisorEvents e;
  // The core schedules at most one switch a step, and logs it as it does.
  e.switch_scheduled = d.switch_scheduled && log.size() > 0;
  if (e.switch_scheduled) e.switch_record = log[log.size() - 1];
  e.fault_entered = d.fault_entered;
  e.run_ended = d.run_ended;
  e.stop_started = d.stop_started;
  e.stop_ended = d.stop_ended;
  e.stop_stood_still = d.stop_stood_still;
  e.operator_outcome = d.operator_outcome;
  return e;
}

}  // namespace servo::components
