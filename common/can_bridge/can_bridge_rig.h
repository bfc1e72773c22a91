#pragma once
#include <memory>
#include <string>
#include <vector>

#include "canopen/drive_file.h"
#include "components/can_drive_rig.h"
#include "service/rig_service.h"

namespace servo::can_bridge {

// servo-can-bridge's own file: either a drive file itself (a real drive,
// the bus from --bus), or a bridge file naming one:
//   drive: sim_drive.yaml            the drive file, relative to this file
//   bus: vbus:auto                   default bus; vbus:auto is a private virtual bus
//   candump_log: PATH                every frame in candump -L format ("" for none)
//   simulated_drive:                 start servo-can-drive-sim on the bus (vbus only)
//     inject: [overcurrent@500]      its --inject faults
//   command_timeout_periods: 3
//   reject_current_above_a: 1000
//   lockstep_tpdo_timeout_ms: 1000
//   lockstep_heartbeat_consumer_ms: 2000
struct BridgeConfig {
  std::string file;
  canopen::DriveFile drive;
  std::string bus = "";
  std::string candump_log;
  bool simulate_drive = false;
  std::vector<std::string> inject;
  int command_timeout_periods = 3;
  double reject_current_above = 1000.0;
  int lockstep_tpdo_timeout_ms = 1000;
  int lockstep_heartbeat_consumer_ms = 2000;
};
BridgeConfig load_bridge_config(const std::string& path);

// The factory of servo-can-bridge: opens the bus (--bus first, then the
// file's), starts the simulated drive when asked, and builds the CanDriveRig.
std::unique_ptr<components::Rig> make_can_bridge_rig(const service::RigServiceContext& context);
// --check: the bridge or drive file (and the EDS it names) read, the bus not opened.
void check_can_bridge_rig(const service::RigServiceContext& context);

}  // namespace servo::can_bridge
