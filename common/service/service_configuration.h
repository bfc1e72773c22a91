// What a service loads before anything runs, in the order every service loads it: the system
// file, the service's own config (--config, else the file the system names for it) and the
// experiment; then whatever the service derives from them (checks across the files, parameters).
//
//   const auto config = service::load_service_configuration<service::ObserverServiceConfig>(
//       kProgram, args, [](const service::SystemConfig& s) { return s.observer_config; },
//       service::load_observer_service_config);
//   if (!config) return 2;  // refused, and logged as "PROGRAM: refused configuration: WHY"
#pragma once

#include <functional>
#include <optional>
#include <string>

#include "experiment/experiment_config.h"
#include "service/service_args.h"
#include "service/service_process.h"
#include "service/system_config.h"

namespace servo::service {

template <class OwnConfig>
struct ServiceConfiguration {
  SystemConfig system;
  OwnConfig own;
  experiment::ExperimentConfig experiment;
};

// Nothing when a file is refused or `derive` throws (logged by load_configuration: exit 2).
template <class OwnConfig>
std::optional<ServiceConfiguration<OwnConfig>> load_service_configuration(
    const char* program, const ServiceArgs& args,
    const std::function<std::string(const SystemConfig&)>& own_file_of_system,
    OwnConfig (*load_own)(const std::string&),
    const std::function<void(const ServiceConfiguration<OwnConfig>&)>& derive = {}) {
  ServiceConfiguration<OwnConfig> loaded;
  if (!load_configuration(program, [&] {
        loaded.system = load_system(args.system);
        loaded.own =
            load_own(args.config.empty() ? own_file_of_system(loaded.system) : args.config);
        loaded.experiment = experiment::load_experiment(args.experiment);
        if (derive) derive(loaded);
      }))
    return std::nullopt;
  return loaded;
}

}  // namespace servo::service
