#pragma once
#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include "can/frame.h"

namespace servo::can {

// A receive filter as SocketCAN defines it: a frame passes when
// (frame.id & mask) == (id & mask) and its format (standard/extended) is the
// filter's. No filter at all passes every frame.
struct Filter {
  std::uint32_t id = 0;
  std::uint32_t mask = 0;
  bool extended = false;
  bool matches(const Frame& f) const {
    return f.extended == extended && (f.id & mask) == (id & mask);
  }
};

// Counters every backend keeps.
struct BusCounters {
  std::uint64_t sent = 0;
  std::uint64_t received = 0;
  std::uint64_t lost = 0;  // frames the receiver fell too far behind to read
};

// A CAN bus endpoint. send() queues a frame for transmission and does not
// wait for the bus; receive() waits at most `timeout` for the next frame
// that passes the filters. An endpoint never receives its own frames.
class Bus {
 public:
  virtual ~Bus() = default;
  // Throws std::runtime_error when the frame cannot be queued.
  virtual void send(const Frame& frame) = 0;
  virtual bool receive(Frame& frame, std::chrono::nanoseconds timeout) = 0;
  virtual void set_filters(const std::vector<Filter>& filters) = 0;
  // The interface name written in logs, e.g. "can0" or "vbus0".
  virtual const std::string& interface_name() const = 0;
  virtual BusCounters counters() const = 0;
};

inline bool passes(const std::vector<Filter>& filters, const Frame& f) {
  if (filters.empty()) return true;
  for (const auto& flt : filters)
    if (flt.matches(f)) return true;
  return false;
}

}  // namespace servo::can
