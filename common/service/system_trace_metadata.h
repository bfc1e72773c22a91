// The run metadata of a trace recorded from a running system (servo-recorder, servo-node
// --trace): what servo-experiment records of the experiment, plus the system file, every
// service's own config, and how the recording was made.
#pragma once

#include <string>

#include "experiment/experiment_config.h"
#include "service/system_config.h"
#include "wire/trace_session.h"

namespace servo::service {

// servo.config gets the system file, the rig, observer, controller (and each controller's own,
// when the system gives one) and supervisor configs and the DDS profile; servo.run gets
// "recorder" = `recorder` (the program writing the trace), "mode", and time_base "wall_clock" in
// real time ("simulated", as servo-experiment's, in lockstep). A real-time writer says how it
// takes its log and publish times (run_keys::kLogTime, kPublishTime).
wire::RunMetadata system_run_metadata(const SystemConfig& system,
                                      const experiment::ExperimentConfig& e,
                                      const std::string& recorder);

}  // namespace servo::service
