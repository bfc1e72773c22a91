#pragma once
#include <memory>
#include <string>
#include <vector>

#include "can_bridge/can_bridge_rig.h"
#include "components/node_cycle.h"
#include "components/simulated_rig.h"
#include "experiment/closed_loop_run.h"
#include "experiment/experiment_config.h"
#include "service/component_configs.h"
#include "service/system_config.h"

namespace servo::components::test {

inline std::string config_path(const std::string& relative) {
  return std::string(SERVO_CONFIG_DIR) + "/" + relative;
}

// How a test wants the node built, beyond the system file and experiment.
struct NodeOptions {
  // The system's run_until_stopped (a deployed system: a run ends by itself
  // after the experiment's duration).
  bool run_until_stopped = false;
  // The rig's file instead of the system file's (a CAN bridge file, say).
  std::string rig_config;
};

// servo-node's composition of a system file and an experiment, built the
// way services/node/main.cpp builds it: the simulated rig, or, for a system
// whose rig_program is servo-can-bridge, the CAN drive rig (the simulated
// drive a process on a private virtual bus).
struct Node {
  service::SystemConfig system;
  experiment::ExperimentConfig e;
  supervision::SupervisorConfig core;
  std::unique_ptr<Rig> rig;
  std::unique_ptr<NodeCycle> cycle;

  Node(const std::string& system_file, const std::string& experiment_file,
       const std::string& active, const NodeOptions& options = {})
      : Node(system_file, experiment::load_experiment(config_path(experiment_file)), active,
             options, experiment_file) {}

  Node(const std::string& system_file, const experiment::ExperimentConfig& experiment,
       const std::string& active, const NodeOptions& options = {},
       const std::string& experiment_file = "") {
    system = service::load_system(config_path(system_file));
    system.run_until_stopped = options.run_until_stopped;
    e = experiment;
    if (system.rig_program == "servo-can-bridge") {
      service::ServiceArgs args;
      args.system = config_path(system_file);
      args.experiment = config_path(experiment_file);
      rig = can_bridge::make_can_bridge_rig(
          {system, e, args, options.rig_config.empty() ? system.rig_config : options.rig_config});
    } else {
      rig = std::make_unique<SimulatedRig>(
          e.truth, e.disturbances, e.base_period, e.observer.b0, e.limits,
          service::load_drive_side_config(system.rig_config), experiment::initial_state(e));
    }
    std::vector<ControllerComponent> controllers;
    for (const auto& id : system.controllers)
      controllers.emplace_back(service::controller_parameters(e, id), e.base_period);
    const auto own = service::load_supervisor_service_config(system.supervisor_config);
    core = service::supervisor_core_config(system, e, own, active);
    cycle = std::make_unique<NodeCycle>(
        *rig,
        ObserverComponent(
            e.observer, e.base_period,
            service::load_observer_service_config(system.observer_config).gap_reset_periods),
        std::move(controllers), SupervisorComponent(core, e.reference, e.base_period),
        e.observer.compensation_delay_cycles);
  }
};

}  // namespace servo::components::test
