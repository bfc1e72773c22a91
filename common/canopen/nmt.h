#pragma once
#include <cstdint>
#include <optional>

#include "can/frame.h"

namespace servo::canopen {

// NMT node control commands (CiA 301 7.2.8.3.1).
enum class NmtCommand : std::uint8_t {
  kStart = 0x01,
  kStop = 0x02,
  kEnterPreOperational = 0x80,
  kResetNode = 0x81,
  kResetCommunication = 0x82,
};

// The NMT states a node reports in its heartbeat (CiA 301 7.2.8.3.2.1).
enum class NmtState : std::uint8_t {
  kBootUp = 0x00,
  kStopped = 0x04,
  kOperational = 0x05,
  kPreOperational = 0x7F,
};

const char* to_string(NmtCommand c);
const char* to_string(NmtState s);

// The NMT frame (COB-ID 0) for `node`, 0 addressing every node.
can::Frame make_nmt(NmtCommand command, int node);
std::optional<std::pair<NmtCommand, int>> parse_nmt(const can::Frame& f);

// A heartbeat or boot-up frame (0x700 + node, one byte: the state).
can::Frame make_heartbeat(int node, NmtState state);
struct Heartbeat {
  int node = 0;
  NmtState state = NmtState::kBootUp;
};
std::optional<Heartbeat> parse_heartbeat(const can::Frame& f);

}  // namespace servo::canopen
