#include "canopen/heartbeat_consumer.h"

namespace servo::canopen {

bool HeartbeatConsumer::on_frame(const can::Frame& f, double now) {
  const auto hb = parse_heartbeat(f);
  if (!hb || hb->node != node_) return false;
  state_ = hb->state;
  if (!lost_) last_ = now;
  return true;
}

bool HeartbeatConsumer::lost(double now) {
  if (started_ && !lost_ && now - last_ > time_) lost_ = true;
  return lost_;
}

}  // namespace servo::canopen
