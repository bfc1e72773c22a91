#pragma once
#include <cstdint>
#include <memory>
#include <string>

#include "can/bus.h"

namespace servo::can {

// A bus specification as the programs take it on --bus:
//   socketcan:IF          a kernel CAN interface (real hardware)
//   vbus:NAME             the virtual bus NAME at the default bitrate
//   vbus:NAME@BITRATE     ... at BITRATE bit/s; vbus:NAME@0 has no bit timing
struct BusSpec {
  enum class Kind { kSocketCan, kVirtual };
  Kind kind = Kind::kVirtual;
  std::string name;
  std::uint32_t bitrate = 1000000;
  bool bitrate_given = false;
};

// Throws std::invalid_argument naming what is wrong with the text.
BusSpec parse_bus_spec(const std::string& text);

// Opens the bus; `default_bitrate` (e.g. the drive file's) applies to a
// virtual bus whose spec gives none. Throws std::runtime_error when the
// bus cannot be opened.
std::unique_ptr<Bus> open_bus(const BusSpec& spec, std::uint32_t default_bitrate = 1000000);

}  // namespace servo::can
