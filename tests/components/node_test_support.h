#pragma once
#include <memory>
#include <string>
#include <vector>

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

// servo-node's composition of a system file and an experiment, built the
// way services/node/main.cpp builds it.
struct Node {
  service::SystemConfig system;
  experiment::ExperimentConfig e;
  std::unique_ptr<SimulatedRig> rig;
  std::unique_ptr<NodeCycle> cycle;

  Node(const std::string& system_file, const std::string& experiment_file,
       const std::string& active) {
    system = service::load_system(config_path(system_file));
    e = experiment::load_experiment(config_path(experiment_file));
    rig = std::make_unique<SimulatedRig>(
        e.truth, e.disturbances, e.base_period, e.observer.b0, e.limits,
        service::load_drive_side_config(system.rig_config), experiment::initial_state(e));
    std::vector<ControllerComponent> controllers;
    for (const auto& id : system.controllers)
      controllers.emplace_back(service::controller_parameters(e, id), e.base_period);
    const auto own = service::load_supervisor_service_config(system.supervisor_config);
    cycle = std::make_unique<NodeCycle>(
        *rig,
        ObserverComponent(
            e.observer, e.base_period,
            service::load_observer_service_config(system.observer_config).gap_reset_periods),
        std::move(controllers),
        SupervisorComponent(service::supervisor_core_config(system, e, own, active), e.reference,
                            e.base_period));
  }
};

}  // namespace servo::components::test
