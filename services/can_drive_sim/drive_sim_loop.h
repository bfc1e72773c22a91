#pragma once
#include <atomic>
#include <functional>
#include <string>

#include "can/bus.h"
#include "canopen/simulated_drive.h"

namespace servo::can_drive_sim {

// Parses one --inject SPEC into `faults`: overcurrent@N, heartbeat-stop@N,
// silence@N (N: the SYNC it starts at, 1 = the first), sdo-abort@0xINDEX or
// sdo-abort@0xINDEX:0xCODE. Throws std::invalid_argument naming the problem.
void parse_injection(const std::string& spec, canopen::DriveFaults& faults);

struct DriveSimLoopOptions {
  // Ends the loop after this long without any frame once the drive has
  // been started (an orphaned simulator must not run forever).
  double idle_exit_s = 30.0;
  // Told when the drive loses its master and when its reaction ends.
  std::function<void(const canopen::MasterLossRecord&)> on_master_loss;
};

// Powers the drive on and serves the bus until `stop`: answers every frame
// and produces the heartbeat. Returns the reason it ended.
std::string run_simulated_drive(can::Bus& bus, canopen::SimulatedDrive& drive,
                                const std::atomic<bool>& stop,
                                const DriveSimLoopOptions& options = {});

}  // namespace servo::can_drive_sim
