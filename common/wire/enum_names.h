#pragma once
// The one table of names of each enum on the wire: supervisor state, drive mode, operator
// action. Every program that prints, writes or parses them (servoctl, servo-launch's status
// files, the supervisor's log) takes them from here, so a state is spelled one way everywhere.
#include <string_view>

#include "idl/DriveCommand.h"
#include "idl/OperatorCommand.h"
#include "idl/SupervisorStatus.h"
#include "supervision/supervisor_state.h"

namespace servo::wire {

// One enumerator: its short name ("RUNNING") and its IDL name ("SUPERVISOR_RUNNING").
template <typename Enum>
struct EnumName {
  Enum value;
  const char* name;
  const char* idl_name;
};

inline constexpr EnumName<SupervisorState> kSupervisorStateNames[] = {
    {SUPERVISOR_IDLE, "IDLE", "SUPERVISOR_IDLE"},
    {SUPERVISOR_ARMED, "ARMED", "SUPERVISOR_ARMED"},
    {SUPERVISOR_RUNNING, "RUNNING", "SUPERVISOR_RUNNING"},
    {SUPERVISOR_FAULT, "FAULT", "SUPERVISOR_FAULT"},
    {SUPERVISOR_STOPPING, "STOPPING", "SUPERVISOR_STOPPING"},
};

inline constexpr EnumName<DriveMode> kDriveModeNames[] = {
    {DRIVE_DISABLED, "DISABLED", "DRIVE_DISABLED"},
    {DRIVE_CURRENT, "CURRENT", "DRIVE_CURRENT"},
};

inline constexpr EnumName<OperatorAction> kOperatorActionNames[] = {
    {OPERATOR_ARM, "ARM", "OPERATOR_ARM"},
    {OPERATOR_DISARM, "DISARM", "OPERATOR_DISARM"},
    {OPERATOR_SWITCH_CONTROLLER, "SWITCH_CONTROLLER", "OPERATOR_SWITCH_CONTROLLER"},
    {OPERATOR_RESET_FAULT, "RESET_FAULT", "OPERATOR_RESET_FAULT"},
    {OPERATOR_STOP, "STOP", "OPERATOR_STOP"},
    {OPERATOR_START, "START", "OPERATOR_START"},
    {OPERATOR_COAST, "COAST", "OPERATOR_COAST"},
};

// The supervisor component's state is the IDL state, enumerator for enumerator.
static_assert(static_cast<int>(supervision::SupervisorState::kIdle) == SUPERVISOR_IDLE &&
              static_cast<int>(supervision::SupervisorState::kArmed) == SUPERVISOR_ARMED &&
              static_cast<int>(supervision::SupervisorState::kRunning) == SUPERVISOR_RUNNING &&
              static_cast<int>(supervision::SupervisorState::kFault) == SUPERVISOR_FAULT &&
              static_cast<int>(supervision::SupervisorState::kStopping) == SUPERVISOR_STOPPING);

// A value outside the table (a newer peer, a corrupt sample) is "UNKNOWN".
constexpr const char* kUnknownEnumName = "UNKNOWN";

// The table of each enum, found by overload.
constexpr const auto& names_of(SupervisorState) { return kSupervisorStateNames; }
constexpr const auto& names_of(DriveMode) { return kDriveModeNames; }
constexpr const auto& names_of(OperatorAction) { return kOperatorActionNames; }

// "RUNNING", "CURRENT", "SWITCH_CONTROLLER".
template <typename Enum>
constexpr const char* name_of(Enum value) {
  for (const EnumName<Enum>& e : names_of(value))
    if (e.value == value) return e.name;
  return kUnknownEnumName;
}

// "SUPERVISOR_RUNNING", "DRIVE_CURRENT", "OPERATOR_SWITCH_CONTROLLER".
template <typename Enum>
constexpr const char* idl_name_of(Enum value) {
  for (const EnumName<Enum>& e : names_of(value))
    if (e.value == value) return e.idl_name;
  return kUnknownEnumName;
}

// Parses the short or the IDL name into `value`; false, `value` untouched, when `text` is
// neither.
template <typename Enum>
constexpr bool parse_name(std::string_view text, Enum& value) {
  for (const EnumName<Enum>& e : names_of(value)) {
    if (text == e.name || text == e.idl_name) {
      value = e.value;
      return true;
    }
  }
  return false;
}

// The supervisor component's state by the same names.
inline constexpr const char* name_of(supervision::SupervisorState state) {
  return name_of(static_cast<SupervisorState>(state));
}
inline constexpr const char* idl_name_of(supervision::SupervisorState state) {
  return idl_name_of(static_cast<SupervisorState>(state));
}

}  // namespace servo::wire
