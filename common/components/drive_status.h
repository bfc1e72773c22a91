#pragma once
#include <cstdint>
#include <string>

namespace servo::components {

// servo::DriveStatus without DDS: the CiA 402 drive's state as the CAN drive
// bridge sees it each cycle. `state` is in the order of the IDL's Cia402State
// (and of canopen::cia402::State).
struct DriveStatusSample {
  std::uint64_t cycle = 0;
  double time_s = 0.0;
  int state = 0;
  std::uint16_t statusword = 0;
  std::uint16_t error_code = 0;
  std::uint8_t error_register = 0;
  double bus_load = 0.0;
  bool heartbeat_ok = true;
  bool fault = false;  // drive in fault, an EMCY with an error, or the heartbeat lost
  std::uint32_t missing_tpdos = 0;
  std::string reason;  // why `fault`, e.g. "EMCY 0x2310 (continuous over current ...)"
};

}  // namespace servo::components
