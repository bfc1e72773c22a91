#pragma once
#include <cstdint>
#include <string>

#include "can/bus.h"

namespace servo::can {

struct VirtualBusOptions {
  std::string name;                 // vbus:NAME; the bus lives in /dev/shm/servo-vbus-NAME
  std::uint32_t bitrate = 1000000;  // bit/s; 0 delivers frames at once (no bit timing)
};

// A CAN bus between processes without any kernel CAN support: a ring of
// frames in POSIX shared memory that every endpoint reads in the order the
// frames were written, with a futex to wake waiting readers.
//
// With a bitrate, the bus is a single wire: a frame occupies it for its
// bits (stuffing included, see bit_timing.h) from max(now, end of the
// previous frame), and is delivered to the readers only at the end of its
// last bit. Frames queue behind each other as on a real bus; there is no
// arbitration (frames go in the order they were sent), no error frames.
//
// The first endpoint creates the bus and fixes its bitrate; later ones must
// ask for the same. A reader that falls more than kSlots frames behind
// loses the oldest and counts them.
class VirtualBus : public Bus {
 public:
  static constexpr std::uint32_t kSlots = 4096;

  explicit VirtualBus(const VirtualBusOptions& options);
  ~VirtualBus() override;
  VirtualBus(const VirtualBus&) = delete;
  VirtualBus& operator=(const VirtualBus&) = delete;

  void send(const Frame& frame) override;
  bool receive(Frame& frame, std::chrono::nanoseconds timeout) override;
  void set_filters(const std::vector<Filter>& filters) override { filters_ = filters; }
  const std::string& interface_name() const override { return interface_name_; }
  BusCounters counters() const override { return counters_; }

  std::uint32_t bitrate() const;
  // Nanoseconds the wire has been busy since the bus was created, all
  // endpoints together (bit-timed buses only).
  std::uint64_t busy_ns() const;
  // Removes the bus's shared memory (tests; a running endpoint keeps its mapping).
  static void remove(const std::string& name);

 private:
  struct Shared;
  std::string name_, interface_name_;
  Shared* shared_ = nullptr;
  std::uint32_t endpoint_ = 0;
  std::uint64_t next_ = 0;  // the sequence number this endpoint reads next
  std::vector<Filter> filters_;
  BusCounters counters_;
};

}  // namespace servo::can
