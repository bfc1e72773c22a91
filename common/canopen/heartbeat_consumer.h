#pragma once
#include <cstdint>

#include "can/frame.h"
#include "canopen/nmt.h"

namespace servo::canopen {

// Watches one node's heartbeat (CiA 301 7.2.8.3.2.2): the node is lost when
// no heartbeat arrived within the consumer time since the last one. Pure:
// times are given, in seconds of any monotonic clock.
class HeartbeatConsumer {
 public:
  HeartbeatConsumer(int node, double consumer_time_s) : node_(node), time_(consumer_time_s) {}

  // Starts watching at `now` (the first heartbeat is due within the time).
  void start(double now) {
    last_ = now;
    started_ = true;
    lost_ = false;
  }
  // True when the frame was this node's heartbeat.
  bool on_frame(const can::Frame& f, double now);
  // Checks the deadline; once lost it stays lost until start() again.
  bool lost(double now);
  NmtState last_state() const { return state_; }
  double consumer_time() const { return time_; }
  double last_heartbeat() const { return last_; }

 private:
  int node_;
  double time_;
  double last_ = 0.0;
  bool started_ = false;
  bool lost_ = false;
  NmtState state_ = NmtState::kBootUp;
};

}  // namespace servo::canopen
