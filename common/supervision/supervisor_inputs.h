#pragma once
#include <array>
#include <string_view>

#include "supervision/drive_status.h"
#include "supervision/supervisor_config.h"

namespace servo::supervision {

// What the operator asked for since the last step; applied at this cycle's
// boundary. The IDL's OperatorCommand maps onto it.
// kDisarm and kStop from RUNNING stop under control (STOPPING, then IDLE);
// kCoast disables the drive at once, the only request that lets the motor
// coast.
enum class OperatorAction {
  kNone,
  kArm,
  kStart,
  kDisarm,
  kStop,
  kCoast,
  kResetFault,
  kSwitchController
};

struct OperatorRequest {
  OperatorAction action = OperatorAction::kNone;
  std::string_view controller_id;  // kSwitchController only; must outlive step()
};

// A sample counts only when present and stamped with the cycle being
// stepped: a stale one is treated as missing.
struct RigSampleInput {
  bool present = false;
  unsigned long long cycle = 0;
  double motor_speed = 0.0;  // rad/s
};

struct ControllerSampleInput {
  bool present = false;
  unsigned long long cycle = 0;
  double current_command = 0.0;  // A
  double speed_command = 0.0;    // rad/s, motor
  bool valid = false;            // the controller's own verdict on its output
  // The controller's process was replaced (a new DDS writer, e.g. systemd
  // restarted it) since its last output the core was given: its state began
  // anew, so it may not go on driving as if nothing happened.
  bool restarted = false;
};

// The newest observer estimate the service holds. Fresh when stamped with
// the cycle being stepped or the one before: the controllers of cycle k use
// the estimate of k - 1.
struct ObserverSampleInput {
  bool present = false;
  unsigned long long cycle = 0;
};

struct SupervisorInputs {
  unsigned long long cycle = 0;  // k, one more than the previous step's
  RigSampleInput rig;
  // Indexed like SupervisorConfig::controllers.
  std::array<ControllerSampleInput, kMaxControllers> controllers{};
  ObserverSampleInput observer;
  // The drive's own report: the rig's safe stop (RigState) or, on real hardware, the CAN
  // bridge's drive. Not present: nothing is known this cycle, and nothing is judged.
  DriveStatus drive;
  OperatorRequest request;
};

}  // namespace servo::supervision
