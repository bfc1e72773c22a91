#pragma once
#include <array>
#include <string_view>

#include "supervision/supervisor_config.h"

namespace servo::supervision {

// What the operator asked for since the last step; applied at this cycle's
// boundary. The IDL's OperatorCommand maps onto it.
enum class OperatorAction { kNone, kArm, kStart, kDisarm, kResetFault, kSwitchController };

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
};

struct SupervisorInputs {
  unsigned long long cycle = 0;  // k, one more than the previous step's
  RigSampleInput rig;
  // Indexed like SupervisorConfig::controllers.
  std::array<ControllerSampleInput, kMaxControllers> controllers{};
  OperatorRequest request;
};

}  // namespace servo::supervision
