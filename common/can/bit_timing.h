#pragma once
#include <cstdint>

#include "can/frame.h"

namespace servo::can {

// Bits a frame occupies on the wire, from start-of-frame to the end of the
// 3-bit interframe space: the stuffed region (SOF through CRC) with the
// stuff bits this frame's content actually needs, plus the 13 fixed bits
// (CRC delimiter, ACK slot and delimiter, 7-bit EOF, 3-bit intermission).
int frame_bits(const Frame& f);

// The stuff bits frame_bits() counted.
int stuff_bits(const Frame& f);

// The worst case over every content of that length (Davis et al. 2007,
// "CAN schedulability analysis: refuted, revisited and revised"):
// g + 8n + 13 + floor((g + 8n - 1) / 4), g = 34 (standard) or 54 (extended).
int worst_case_frame_bits(int data_bytes, bool extended);

// CRC-15/CAN (polynomial 0x4599) of `count` bits, most significant first.
std::uint16_t crc15(const std::uint8_t* bits, int count);

}  // namespace servo::can
