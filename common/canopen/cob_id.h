#pragma once
#include <cstdint>

namespace servo::canopen {

// The predefined connection set of CiA 301 (function code + node id).
namespace cob {
constexpr std::uint32_t kNmt = 0x000;
constexpr std::uint32_t kSync = 0x080;
constexpr std::uint32_t kEmcy = 0x080;                            // + node
constexpr std::uint32_t kTpdo[4] = {0x180, 0x280, 0x380, 0x480};  // + node
constexpr std::uint32_t kRpdo[4] = {0x200, 0x300, 0x400, 0x500};  // + node
constexpr std::uint32_t kSdoTx = 0x580;                           // server -> client, + node
constexpr std::uint32_t kSdoRx = 0x600;                           // client -> server, + node
constexpr std::uint32_t kHeartbeat = 0x700;                       // + node
}  // namespace cob

constexpr bool valid_node_id(int node) { return node >= 1 && node <= 127; }

}  // namespace servo::canopen
