#include "can/frame.h"

#include <cstdio>

namespace servo::can {

Frame make_frame(std::uint32_t id, std::initializer_list<std::uint8_t> bytes) {
  Frame f;
  f.id = id;
  for (std::uint8_t b : bytes) {
    if (f.length == 8) break;
    f.data[f.length++] = b;
  }
  return f;
}

std::string to_text(const Frame& f) {
  char buf[40];
  int n = std::snprintf(buf, sizeof buf, f.extended ? "%08X#" : "%03X#", f.id);
  std::string s(buf, static_cast<std::size_t>(n));
  if (f.remote) return s + "R";
  static const char* kHex = "0123456789ABCDEF";
  for (std::uint8_t i = 0; i < f.length && i < 8; ++i) {
    s += kHex[f.data[i] >> 4];
    s += kHex[f.data[i] & 0xF];
  }
  return s;
}

}  // namespace servo::can
