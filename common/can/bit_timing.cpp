#include "can/bit_timing.h"

#include <array>

namespace servo::can {
namespace {

constexpr int kFixedTailBits = 13;
// SOF + 29-bit id + SRR/IDE/RTR/r1/r0 + DLC + 64 data + CRC15 at most.
constexpr int kMaxStuffable = 1 + 29 + 5 + 4 + 64 + 15;

struct BitStream {
  std::array<std::uint8_t, kMaxStuffable> bits{};
  int count = 0;
  void put(std::uint32_t value, int width) {
    for (int i = width - 1; i >= 0; --i) bits[static_cast<std::size_t>(count++)] = (value >> i) & 1;
  }
};

BitStream stuffable_bits(const Frame& f) {
  BitStream s;
  const int length = f.length > 8 ? 8 : f.length;
  s.put(0, 1);  // SOF
  if (f.extended) {
    s.put(f.id >> 18, 11);
    s.put(1, 1);  // SRR
    s.put(1, 1);  // IDE
    s.put(f.id & 0x3FFFF, 18);
    s.put(f.remote ? 1 : 0, 1);
    s.put(0, 2);  // r1, r0
  } else {
    s.put(f.id, 11);
    s.put(f.remote ? 1 : 0, 1);
    s.put(0, 2);  // IDE, r0
  }
  s.put(static_cast<std::uint32_t>(length), 4);
  if (!f.remote)
    for (int i = 0; i < length; ++i) s.put(f.data[static_cast<std::size_t>(i)], 8);
  const std::uint16_t crc = crc15(s.bits.data(), s.count);
  s.put(crc, 15);
  return s;
}

}  // namespace

std::uint16_t crc15(const std::uint8_t* bits, int count) {
  std::uint16_t crc = 0;
  for (int i = 0; i < count; ++i) {
    const bool next = ((crc >> 14) & 1) ^ (bits[i] & 1);
    crc = static_cast<std::uint16_t>((crc << 1) & 0x7FFF);
    if (next) crc ^= 0x4599;
  }
  return crc;
}

int stuff_bits(const Frame& f) {
  const BitStream s = stuffable_bits(f);
  int stuffed = 0;
  int run = 0;
  std::uint8_t last = 2;
  for (int i = 0; i < s.count; ++i) {
    const std::uint8_t b = s.bits[static_cast<std::size_t>(i)];
    if (b == last) {
      ++run;
    } else {
      last = b;
      run = 1;
    }
    if (run == 5) {
      // The complement goes on the wire and starts the next run.
      ++stuffed;
      last = static_cast<std::uint8_t>(1 - b);
      run = 1;
    }
  }
  return stuffed;
}

int frame_bits(const Frame& f) {
  const BitStream s = stuffable_bits(f);
  return s.count + stuff_bits(f) + kFixedTailBits;
}

int worst_case_frame_bits(int data_bytes, bool extended) {
  const int g = extended ? 54 : 34;
  const int n = data_bytes < 0 ? 0 : (data_bytes > 8 ? 8 : data_bytes);
  return g + 8 * n + kFixedTailBits + (g + 8 * n - 1) / 4;
}

}  // namespace servo::can
