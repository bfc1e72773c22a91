#include "node_configuration.h"

#include <cmath>

#include "can_bridge/can_bridge_rig.h"
#include "config/config_node.h"
#include "service/rig_service.h"

namespace servo::node {

NodeConfiguration load_node_configuration(const service::ServiceArgs& args) {
  NodeConfiguration c;
  c.system = service::load_system(args.system);
  if (c.system.composition != service::SystemConfig::Composition::kSingleProcess)
    throw config::ConfigError(c.system.file, "composition",
                              "servo-node runs systems with composition: single_process (this "
                              "one starts a process a service: use servo-launch or the units)");
  c.experiment = experiment::load_experiment(args.experiment);
  const experiment::ExperimentConfig& e = c.experiment;
  if (e.kind != experiment::ExperimentConfig::Kind::kClosedLoop)
    throw config::ConfigError(args.experiment, "kind", "the services run closed-loop experiments");
  if (std::fabs(e.base_period - c.system.period) > 1e-12)
    throw config::ConfigError(args.experiment, "base_period_s",
                              "differs from the system's period_s in " + c.system.file);
  c.observer = service::load_observer_service_config(c.system.observer_config);
  for (const auto& id : c.system.controllers) {
    c.controllers.push_back(service::controller_parameters(e, id));
    c.controller_services.push_back(
        service::load_controller_service_config(c.system.controller_config_for(id)));
  }
  c.supervisor = service::load_supervisor_service_config(c.system.supervisor_config);
  c.supervisor_core = service::supervisor_core_config(c.system, e, c.supervisor, args.id);
  // One cycle steps everything, once: a jump in the sequence cannot be jitter.
  c.supervisor_core.cycle_gap_is_fault = true;
  return c;
}

namespace {

bool drives_a_can_bridge(const NodeConfiguration& c) {
  return c.system.rig_program == "servo-can-bridge";
}

service::RigServiceContext rig_context(const NodeConfiguration& c,
                                       const service::ServiceArgs& args) {
  return {c.system, c.experiment, args, args.config.empty() ? c.system.rig_config : args.config};
}

}  // namespace

void check_node_rig(const NodeConfiguration& c, const service::ServiceArgs& args) {
  if (drives_a_can_bridge(c))
    can_bridge::check_can_bridge_rig(rig_context(c, args));
  else
    service::check_simulated_rig(rig_context(c, args));
}

std::unique_ptr<components::Rig> make_node_rig(const char* program, const NodeConfiguration& c,
                                               const service::ServiceArgs& args) {
  const service::RigFactory factory = drives_a_can_bridge(c)
                                          ? service::RigFactory(can_bridge::make_can_bridge_rig)
                                          : service::RigFactory(service::make_simulated_rig);
  return service::make_rig_or_report(program, factory, rig_context(c, args));
}

}  // namespace servo::node
