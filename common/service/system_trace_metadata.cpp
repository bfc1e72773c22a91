#include "service/system_trace_metadata.h"

#include "bridge/experiment_trace.h"

namespace servo::service {

bridge::RunMetadata system_run_metadata(const SystemConfig& system,
                                        const experiment::ExperimentConfig& e,
                                        const std::string& recorder) {
  bridge::RunMetadata metadata = bridge::run_metadata(e);
  metadata.config_files.push_back({"system", system.file});
  metadata.config_files.push_back({"rig_service", system.rig_config});
  metadata.config_files.push_back({"observer_service", system.observer_config});
  metadata.config_files.push_back({"controller_service", system.controller_config});
  for (const auto& [id, file] : system.controller_configs)
    metadata.config_files.push_back({"controller_service_" + id, file});
  metadata.config_files.push_back({"supervisor_service", system.supervisor_config});
  metadata.config_files.push_back({"dds_profile", system.dds_profile});
  metadata.run["recorder"] = recorder;
  metadata.run["mode"] = system.mode == SystemConfig::Mode::kLockstep ? "lockstep" : "realtime";
  metadata.run["log_time"] = "the sample's time_s";
  return metadata;
}

}  // namespace servo::service
