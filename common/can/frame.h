#pragma once
#include <array>
#include <cstdint>
#include <initializer_list>
#include <string>

namespace servo::can {

// One classic CAN frame (no CAN FD): an 11-bit or 29-bit identifier, the
// remote-request flag and up to 8 data bytes.
struct Frame {
  static constexpr std::uint32_t kMaxStandardId = 0x7FF;
  static constexpr std::uint32_t kMaxExtendedId = 0x1FFFFFFF;

  std::uint32_t id = 0;
  bool extended = false;
  bool remote = false;
  std::uint8_t length = 0;  // 0..8
  std::array<std::uint8_t, 8> data{};

  // True when the identifier fits its format and the length is at most 8.
  bool valid() const { return length <= 8 && id <= (extended ? kMaxExtendedId : kMaxStandardId); }
};

inline bool operator==(const Frame& a, const Frame& b) {
  if (a.id != b.id || a.extended != b.extended || a.remote != b.remote || a.length != b.length)
    return false;
  for (std::uint8_t i = 0; i < a.length && i < 8; ++i)
    if (a.data[i] != b.data[i]) return false;
  return true;
}
inline bool operator!=(const Frame& a, const Frame& b) { return !(a == b); }

// A standard data frame from bytes.
Frame make_frame(std::uint32_t id, std::initializer_list<std::uint8_t> bytes);

// Little-endian field access, the byte order of CANopen.
inline std::uint32_t get_le(const Frame& f, int offset, int bytes) {
  std::uint32_t v = 0;
  for (int i = bytes - 1; i >= 0; --i) v = (v << 8) | f.data[static_cast<std::size_t>(offset + i)];
  return v;
}
inline void put_le(Frame& f, int offset, int bytes, std::uint32_t v) {
  for (int i = 0; i < bytes; ++i) {
    f.data[static_cast<std::size_t>(offset + i)] = static_cast<std::uint8_t>(v & 0xFF);
    v >>= 8;
  }
}

// "123#DEADBEEF" (candump's compact form); "123#R" for a remote frame.
std::string to_text(const Frame& f);

}  // namespace servo::can
