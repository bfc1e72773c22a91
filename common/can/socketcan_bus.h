#pragma once
#include <linux/can.h>

#include <string>

#include "can/bus.h"

namespace servo::can {

// Conversions to and from the kernel's struct can_frame (EFF/RTR flags in
// the identifier's top bits).
struct can_frame to_socketcan(const Frame& f);
Frame from_socketcan(const struct can_frame& f);
struct can_filter to_socketcan(const Filter& f);

// A raw CAN_RAW socket bound to one interface (socketcan:can0), non-blocking;
// receive() polls. Throws std::runtime_error with what to do when the
// kernel has no CAN support or the interface does not exist.
class SocketCanBus : public Bus {
 public:
  explicit SocketCanBus(const std::string& interface_name);
  ~SocketCanBus() override;
  SocketCanBus(const SocketCanBus&) = delete;
  SocketCanBus& operator=(const SocketCanBus&) = delete;

  void send(const Frame& frame) override;
  bool receive(Frame& frame, std::chrono::nanoseconds timeout) override;
  void set_filters(const std::vector<Filter>& filters) override;
  const std::string& interface_name() const override { return name_; }
  BusCounters counters() const override { return counters_; }

 private:
  std::string name_;
  int fd_ = -1;
  BusCounters counters_;
};

// The message for a socket(AF_CAN) failure with errno `error`.
std::string socketcan_unavailable_message(const std::string& interface_name, int error);

}  // namespace servo::can
