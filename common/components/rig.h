#pragma once
#include <cstdint>

#include "control/quick_stop.h"
#include "control/rig_simulator.h"
#include "supervision/drive_status.h"

namespace servo::components {

// The drive command of one cycle as the rig receives it (servo::DriveCommand
// without DDS): the supervisor's decision for cycle `cycle`.
struct DriveCommandSample {
  std::uint64_t cycle = 0;
  double time_s = 0.0;
  double current_command = 0.0;  // A, q-axis current
  bool enable = false;           // false: the drive must not produce torque
  bool current_mode = false;     // DRIVE_CURRENT; false is DRIVE_DISABLED
};

using supervision::DriveStatus;

// The rig, seen from the cycle: the simulated rig and the CAN drive bridge
// both implement it, so servo-rig-sim, servo-can-bridge and servo-node
// drive either through one loop.
//
// Per cycle k, in this order:
//   begin_cycle(): the rig advances one period with the command it holds and
//     returns the sample of cycle k (for CAN: SYNC out, the drive's TPDOs in);
//   end_cycle(cmd): cmd is the supervisor's DriveCommand of cycle k, or
//     nullptr when none arrived in time; the rig decides what it holds for
//     the next period (apply, hold, or its own safe stop).
// Cycle 0 is sampled without advancing.
class Rig {
 public:
  virtual ~Rig() = default;
  virtual RigSample begin_cycle() = 0;
  virtual void end_cycle(const DriveCommandSample* command) = 0;
  // The drive side's status after the last cycle (present set): what
  // RigState carries beside the sample, and for a rig with a CiA 402 drive
  // behind it (the CAN bridge) the drive's own state (cia402_known).
  virtual DriveStatus drive_status() const = 0;
  // The cycle the next begin_cycle() returns.
  virtual std::uint64_t next_cycle() const = 0;
  // The run is over (its last cycle, or a stop signal): a rig with a drive
  // behind it stops the motor under control and releases the drive. Called
  // once, after the last end_cycle(), off the cycle's timing.
  virtual void release() {}
};

}  // namespace servo::components
