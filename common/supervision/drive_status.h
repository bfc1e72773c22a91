#pragma once
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string_view>

#include "control/quick_stop.h"

namespace servo::supervision {

// The drive side's status of one cycle, the one shape for every rig, servo-node's records, the
// supervisor's inputs and RigState's drive fields (wire::to_idl / drive_status_of convert).
// Fixed size, no heap: it is copied whole every cycle.
//
// Every rig fills the first part (what RigState carries). A rig with a CiA 402 drive behind it
// (the CAN bridge) also fills the second and sets cia402_known; its fault, error code and reason
// are then the drive's.
struct DriveStatus {
  // RigState's drive_fault_reason is a string<160>; a NUL ends it here.
  static constexpr std::size_t kReasonCapacity = QuickStop::kReasonCapacity;

  // Reported for this cycle. Not present (a missing rig sample): nothing is known, and the
  // supervisor judges nothing.
  bool present = false;
  std::uint32_t rejected_commands = 0;  // non-finite or implausible commands, never applied
  bool safe_stop_latched = false;       // the rig's own safe stop (commands lost) is latched
  bool truth_valid = false;             // the sample carries simulation truth
  bool fault = false;                   // the drive is in fault (EMCY, statusword, heartbeat lost)
  std::uint16_t error_code = 0;  // while in fault, its error code (CiA 402 0x603F); 0 otherwise
  char reason[kReasonCapacity] = {};  // why it stopped or faulted; empty otherwise

  // The CiA 402 drive's own state, valid when cia402_known.
  bool cia402_known = false;
  int cia402_state = 0;  // a canopen::cia402::State, as its underlying value
  std::uint16_t statusword = 0;
  std::uint8_t error_register = 0;  // of the last EMCY (0x1001)
  double bus_load = 0.0;  // fraction of the bus's time the cyclic traffic takes (worst case)
  bool heartbeat_ok = true;
  std::uint32_t missing_tpdos = 0;

  // Copies `why`, cut at kReasonCapacity - 1 characters (and at an embedded NUL).
  void set_reason(std::string_view why) noexcept {
    std::size_t n = why.size() < kReasonCapacity - 1 ? why.size() : kReasonCapacity - 1;
    if (n > 0) {
      const void* nul = std::memchr(why.data(), '\0', n);
      if (nul != nullptr) n = static_cast<std::size_t>(static_cast<const char*>(nul) - why.data());
      std::memcpy(reason, why.data(), n);
    }
    reason[n] = '\0';
  }
  std::string_view reason_text() const noexcept { return std::string_view(reason); }
};

}  // namespace servo::supervision
