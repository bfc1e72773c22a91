#pragma once
#include <cstdint>

namespace servo::canopen::cia402 {

// The power drive system's states (CiA 402-2, figure "state machine").
enum class State {
  kNotReadyToSwitchOn,
  kSwitchOnDisabled,
  kReadyToSwitchOn,
  kSwitchedOn,
  kOperationEnabled,
  kQuickStopActive,
  kFaultReactionActive,
  kFault,
};
const char* to_string(State s);

// Statusword (0x6041) bits.
namespace status {
constexpr std::uint16_t kReadyToSwitchOn = 1u << 0;
constexpr std::uint16_t kSwitchedOn = 1u << 1;
constexpr std::uint16_t kOperationEnabled = 1u << 2;
constexpr std::uint16_t kFault = 1u << 3;
constexpr std::uint16_t kVoltageEnabled = 1u << 4;
constexpr std::uint16_t kQuickStop = 1u << 5;  // 0: a quick stop is active
constexpr std::uint16_t kSwitchOnDisabled = 1u << 6;
constexpr std::uint16_t kWarning = 1u << 7;
constexpr std::uint16_t kRemote = 1u << 9;
constexpr std::uint16_t kTargetReached = 1u << 10;
constexpr std::uint16_t kInternalLimitActive = 1u << 11;
}  // namespace status

// The state a statusword reports (bits 0-3, 5, 6 as the standard's table).
State decode_statusword(std::uint16_t statusword);
// The statusword bits 0-6 a drive in state `s` reports (voltage enabled
// where power is on).
std::uint16_t statusword_bits(State s);

// Device control commands and their controlword (0x6040) values.
enum class Command {
  kShutdown,          // 0x06: transitions 2, 6, 8
  kSwitchOn,          // 0x07: transition 3
  kEnableOperation,   // 0x0F: transitions 4, 16 (and 3+4 from ready to switch on)
  kDisableOperation,  // 0x07: transition 5
  kDisableVoltage,    // 0x00: transitions 7, 9, 10, 12
  kQuickStop,         // 0x02: transitions 7, 10, 11
  kFaultReset,        // 0x80 (rising edge of bit 7): transition 15
};
const char* to_string(Command c);
std::uint16_t controlword(Command c);

// The command a drive reads from a controlword, given the previous one
// (fault reset is the rising edge of bit 7).
Command decode_controlword(std::uint16_t controlword, std::uint16_t previous);

// The drive side: the transition a command causes in state `s`, or `s`
// when the command does not apply there. Transitions 0-1 (power on) and
// 13-14 (fault) are the drive's own, see DriveStateMachine.
State transition(State s, Command c);

// What the master sends to bring a drive from `s` towards operation
// enabled (enable) or towards switch on disabled / ready (disable): the
// next command of the sequence 0x06, 0x07, 0x0F, or shutdown. A drive in
// fault is left alone (fault reset is an operator's decision).
Command next_command(State s, bool enable);

// The drive's own state machine: power-on (transitions 0, 1), the
// commands, and faults (13, 14).
class DriveStateMachine {
 public:
  // After power-on / reset node: switch on disabled.
  void reset() {
    state_ = State::kSwitchOnDisabled;
    previous_controlword_ = 0;
  }
  // Applies one received controlword; returns the new state.
  State on_controlword(std::uint16_t controlword);
  // A fault: transition 13 then 14.
  void fault() { state_ = State::kFault; }
  // A fault with a reaction to carry out first (transition 13): the drive
  // decelerates under torque, then fault() ends it (14).
  void begin_fault_reaction() { state_ = State::kFaultReactionActive; }
  // The drive's own quick stop (transition 11 without the master's
  // command) and its end, disabled (12).
  void quick_stop() { state_ = State::kQuickStopActive; }
  void switch_on_disabled() { state_ = State::kSwitchOnDisabled; }
  State state() const { return state_; }
  bool torque_enabled() const { return state_ == State::kOperationEnabled; }

 private:
  State state_ = State::kSwitchOnDisabled;
  std::uint16_t previous_controlword_ = 0;
};

// Modes of operation (0x6060 / 0x6061).
namespace mode {
constexpr std::int8_t kCyclicSynchronousPosition = 8;
constexpr std::int8_t kCyclicSynchronousVelocity = 9;
constexpr std::int8_t kCyclicSynchronousTorque = 10;
}  // namespace mode

}  // namespace servo::canopen::cia402
