#pragma once

namespace servo::supervision {

// The supervisor's modes, in the order of the IDL enum SupervisorState.
// Current reaches the motor only while kRunning.
enum class SupervisorState { kIdle, kArmed, kRunning, kFault };

inline const char* to_string(SupervisorState state) {
  switch (state) {
    case SupervisorState::kIdle:
      return "IDLE";
    case SupervisorState::kArmed:
      return "ARMED";
    case SupervisorState::kRunning:
      return "RUNNING";
    case SupervisorState::kFault:
      return "FAULT";
  }
  return "?";
}

}  // namespace servo::supervision
