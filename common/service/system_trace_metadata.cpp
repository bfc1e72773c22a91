#include "service/system_trace_metadata.h"

#include "wire/experiment_trace.h"

namespace servo::service {

wire::RunMetadata system_run_metadata(const SystemConfig& system,
                                      const experiment::ExperimentConfig& e,
                                      const std::string& recorder) {
  wire::RunMetadata metadata = wire::run_metadata(e);
  metadata.config_files.push_back({"system", system.file});
  metadata.config_files.push_back({"rig_service", system.rig_config});
  metadata.config_files.push_back({"observer_service", system.observer_config});
  metadata.config_files.push_back({"controller_service", system.controller_config});
  for (const auto& [id, file] : system.controller_configs)
    metadata.config_files.push_back({"controller_service_" + id, file});
  metadata.config_files.push_back({"supervisor_service", system.supervisor_config});
  metadata.config_files.push_back({"dds_profile", system.dds_profile});
  metadata.run["recorder"] = recorder;
  const bool lockstep = system.mode == SystemConfig::Mode::kLockstep;
  metadata.run["mode"] = lockstep ? "lockstep" : "realtime";
  // Lockstep runs in simulated time (what run_metadata(e) says); real time on the wall clock,
  // each writer saying how it takes the release (wire::run_keys::kLogTime).
  if (!lockstep) metadata.run[wire::run_keys::kTimeBase] = wire::time_bases::kWallClock;
  return metadata;
}

}  // namespace servo::service
