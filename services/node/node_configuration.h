#pragma once
#include <memory>
#include <vector>

#include "components/rig.h"
#include "control/cascade_controller.h"
#include "experiment/experiment_config.h"
#include "service/component_configs.h"
#include "service/service_args.h"
#include "service/system_config.h"
#include "supervision/supervisor_config.h"

namespace servo::node {

// Everything servo-node reads before it runs: the system file, the
// experiment and every hosted service's own file.
struct NodeConfiguration {
  service::SystemConfig system;
  experiment::ExperimentConfig experiment;
  service::ObserverServiceConfig observer;
  std::vector<CascadeParameters> controllers;
  std::vector<service::ControllerServiceConfig> controller_services;
  service::SupervisorServiceConfig supervisor;
  supervision::SupervisorConfig supervisor_core;
};

// Throws config::ConfigError naming the file and key of what is refused.
NodeConfiguration load_node_configuration(const service::ServiceArgs& args);

// --check: the rig's own file read, without building the rig.
void check_node_rig(const NodeConfiguration& c, const service::ServiceArgs& args);
// The system file's rig_program: the simulated rig or the CAN drive rig;
// nullptr after logging why it could not be built.
std::unique_ptr<components::Rig> make_node_rig(const char* program, const NodeConfiguration& c,
                                               const service::ServiceArgs& args);

}  // namespace servo::node
