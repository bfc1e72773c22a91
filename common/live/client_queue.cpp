#include "live/client_queue.h"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "live/foxglove_protocol.h"

namespace servo::live {

ClientQueue::ClientQueue(std::size_t stream_depth) : stream_depth_(stream_depth) {
  if (stream_depth == 0) throw std::invalid_argument("ClientQueue: stream_depth must be >= 1");
}

std::string ClientQueue::subscribe(std::uint32_t subscription_id, const LiveChannel& channel) {
  for (const Queue& q : queues_) {
    if (q.subscription_id == subscription_id)
      return "subscription id " + std::to_string(subscription_id) + " is already in use";
    if (q.channel_id == channel.id)
      return "channel " + std::to_string(channel.id) + " (" + channel.topic +
             ") is already subscribed";
  }
  Queue q;
  q.subscription_id = subscription_id;
  q.channel_id = channel.id;
  q.depth = channel.policy == QueuePolicy::kKeepLatest ? 1 : stream_depth_;
  queues_.push_back(std::move(q));
  return {};
}

std::string ClientQueue::unsubscribe(std::uint32_t subscription_id) {
  const auto it = std::find_if(queues_.begin(), queues_.end(), [&](const Queue& q) {
    return q.subscription_id == subscription_id;
  });
  if (it == queues_.end()) return "no subscription " + std::to_string(subscription_id);
  for (auto& frame : it->frames) keep_spare(std::move(frame));
  const auto index = static_cast<std::size_t>(it - queues_.begin());
  queues_.erase(it);
  if (next_ > index) --next_;
  if (next_ >= queues_.size()) next_ = 0;
  return {};
}

bool ClientQueue::subscribed(std::uint32_t channel_id) const {
  return std::any_of(queues_.begin(), queues_.end(),
                     [&](const Queue& q) { return q.channel_id == channel_id; });
}

void ClientQueue::push(const LiveChannel& channel, std::uint64_t log_time_ns,
                       const std::uint8_t* bytes, std::size_t size) {
  for (Queue& q : queues_) {
    if (q.channel_id != channel.id) continue;
    std::vector<std::uint8_t> frame;
    if (q.frames.size() >= q.depth) {
      // Full: the oldest goes (for keep-latest, the one waiting), counted.
      frame = std::move(q.frames.front());
      q.frames.pop_front();
      if (channel.policy == QueuePolicy::kKeepLatest)
        ++superseded_;
      else
        ++drops_[channel.id];
    } else if (!spare_.empty()) {
      frame = std::move(spare_.back());
      spare_.pop_back();
    }
    message_data_frame(q.subscription_id, log_time_ns, bytes, size, frame);
    q.frames.push_back(std::move(frame));
    return;
  }
}

void ClientQueue::push_time(std::uint64_t time_ns) {
  time_frame(time_ns, time_);
  time_waiting_ = true;
}

bool ClientQueue::pop(std::vector<std::uint8_t>& frame) {
  if (time_waiting_) {
    time_waiting_ = false;
    frame.swap(time_);
    return true;
  }
  for (std::size_t tried = 0; tried < queues_.size(); ++tried) {
    Queue& q = queues_[next_];
    next_ = (next_ + 1) % queues_.size();
    if (q.frames.empty()) continue;
    // The caller's buffer becomes a spare: its capacity serves a later push.
    if (frame.capacity() > 0) keep_spare(std::move(frame));
    frame = std::move(q.frames.front());
    q.frames.pop_front();
    return true;
  }
  return false;
}

void ClientQueue::keep_spare(std::vector<std::uint8_t>&& frame) {
  if (spare_.size() < stream_depth_) spare_.push_back(std::move(frame));
}

std::size_t ClientQueue::queued_frames() const {
  std::size_t n = time_waiting_ ? 1 : 0;
  for (const Queue& q : queues_) n += q.frames.size();
  return n;
}

std::size_t ClientQueue::queued_bytes() const {
  std::size_t n = time_waiting_ ? time_.size() : 0;
  for (const Queue& q : queues_)
    for (const auto& f : q.frames) n += f.size();
  return n;
}

std::uint64_t ClientQueue::total_drops() const {
  std::uint64_t n = 0;
  for (const auto& [channel, count] : drops_) n += count;
  return n;
}

}  // namespace servo::live
