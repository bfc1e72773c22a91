#include "can/open_bus.h"

#include <cstdlib>
#include <stdexcept>

#include "can/socketcan_bus.h"
#include "can/virtual_bus.h"

namespace servo::can {

BusSpec parse_bus_spec(const std::string& text) {
  BusSpec s;
  const auto colon = text.find(':');
  if (colon == std::string::npos)
    throw std::invalid_argument("bus '" + text + "': expected socketcan:IF or vbus:NAME[@BITRATE]");
  const std::string kind = text.substr(0, colon);
  std::string rest = text.substr(colon + 1);
  if (kind == "socketcan") {
    s.kind = BusSpec::Kind::kSocketCan;
  } else if (kind == "vbus") {
    s.kind = BusSpec::Kind::kVirtual;
    const auto at = rest.find('@');
    if (at != std::string::npos) {
      const std::string rate = rest.substr(at + 1);
      char* end = nullptr;
      const unsigned long v = std::strtoul(rate.c_str(), &end, 10);
      if (rate.empty() || *end != '\0' || v > 8000000)
        throw std::invalid_argument("bus '" + text + "': bitrate '" + rate +
                                    "' is not a number of bit/s up to 8000000");
      s.bitrate = static_cast<std::uint32_t>(v);
      s.bitrate_given = true;
      rest = rest.substr(0, at);
    }
  } else {
    throw std::invalid_argument("bus '" + text + "': unknown kind '" + kind +
                                "' (socketcan or vbus)");
  }
  if (rest.empty() || rest.find('/') != std::string::npos)
    throw std::invalid_argument("bus '" + text + "': missing or invalid name");
  s.name = rest;
  return s;
}

std::unique_ptr<Bus> open_bus(const BusSpec& spec, std::uint32_t default_bitrate) {
  if (spec.kind == BusSpec::Kind::kSocketCan) return std::make_unique<SocketCanBus>(spec.name);
  VirtualBusOptions o;
  o.name = spec.name;
  o.bitrate = spec.bitrate_given ? spec.bitrate : default_bitrate;
  return std::make_unique<VirtualBus>(o);
}

}  // namespace servo::can
