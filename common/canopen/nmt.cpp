#include "canopen/nmt.h"

#include "canopen/cob_id.h"

namespace servo::canopen {

const char* to_string(NmtCommand c) {
  switch (c) {
    case NmtCommand::kStart:
      return "start remote node";
    case NmtCommand::kStop:
      return "stop remote node";
    case NmtCommand::kEnterPreOperational:
      return "enter pre-operational";
    case NmtCommand::kResetNode:
      return "reset node";
    case NmtCommand::kResetCommunication:
      return "reset communication";
  }
  return "unknown NMT command";
}

const char* to_string(NmtState s) {
  switch (s) {
    case NmtState::kBootUp:
      return "boot-up";
    case NmtState::kStopped:
      return "stopped";
    case NmtState::kOperational:
      return "operational";
    case NmtState::kPreOperational:
      return "pre-operational";
  }
  return "unknown NMT state";
}

can::Frame make_nmt(NmtCommand command, int node) {
  return can::make_frame(cob::kNmt,
                         {static_cast<std::uint8_t>(command), static_cast<std::uint8_t>(node)});
}

std::optional<std::pair<NmtCommand, int>> parse_nmt(const can::Frame& f) {
  if (f.extended || f.remote || f.id != cob::kNmt || f.length != 2) return std::nullopt;
  switch (f.data[0]) {
    case 0x01:
    case 0x02:
    case 0x80:
    case 0x81:
    case 0x82:
      return std::make_pair(static_cast<NmtCommand>(f.data[0]), static_cast<int>(f.data[1]));
    default:
      return std::nullopt;
  }
}

can::Frame make_heartbeat(int node, NmtState state) {
  return can::make_frame(cob::kHeartbeat + static_cast<std::uint32_t>(node),
                         {static_cast<std::uint8_t>(state)});
}

std::optional<Heartbeat> parse_heartbeat(const can::Frame& f) {
  if (f.extended || f.remote || f.length != 1 || f.id <= cob::kHeartbeat ||
      f.id > cob::kHeartbeat + 127)
    return std::nullopt;
  const std::uint8_t s = f.data[0] & 0x7F;  // bit 7 is the node-guarding toggle
  if (s != 0x00 && s != 0x04 && s != 0x05 && s != 0x7F) return std::nullopt;
  return Heartbeat{static_cast<int>(f.id - cob::kHeartbeat), static_cast<NmtState>(s)};
}

}  // namespace servo::canopen
