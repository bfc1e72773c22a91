// What waits for one WebSocket client: its subscriptions, and for each a bounded queue of encoded
// message-data frames, so that a fast topic filling the client's link can never push out the
// newest sample of a slow one (foxglove_bridge drops per connection; users lost state
// transitions). Queues follow the channel's QueuePolicy: keep-latest holds one frame, replaced by
// each new sample; drop-oldest holds up to `stream_depth` and counts what it pushes out. The
// newest time frame waits in a slot of its own and goes first.
//
// pop() takes the subscriptions in turn (one frame each), so every channel gets its share of the
// link. Pure: no sockets, no clocks; one thread uses a ClientQueue at a time.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <map>
#include <string>
#include <vector>

#include "live/live_channel.h"

namespace servo::live {

class ClientQueue {
 public:
  explicit ClientQueue(std::size_t stream_depth);

  // Empty when done; else why not (a duplicate subscription id or channel). The channel must
  // exist: the caller checks it against its table.
  std::string subscribe(std::uint32_t subscription_id, const LiveChannel& channel);
  // Drops what waits for it. Empty when done; else why not (no such subscription).
  std::string unsubscribe(std::uint32_t subscription_id);
  bool subscribed(std::uint32_t channel_id) const;

  // A sample of `channel`, queued for its subscription if there is one.
  void push(const LiveChannel& channel, std::uint64_t log_time_ns, const std::uint8_t* bytes,
            std::size_t size);
  // The clock (time frame): only the newest waits.
  void push_time(std::uint64_t time_ns);

  // The next frame to send into `frame`; false when nothing waits.
  bool pop(std::vector<std::uint8_t>& frame);

  std::size_t queued_frames() const;
  std::size_t queued_bytes() const;
  // Stream samples pushed out of a full queue, by channel id: lost to this client. A channel's
  // count survives its unsubscribe.
  const std::map<std::uint32_t, std::uint64_t>& drops() const { return drops_; }
  std::uint64_t total_drops() const;
  // State samples replaced by a newer one before they were sent: not lost, since the client
  // gets the newer, but a sign that its link was full for a moment.
  std::uint64_t superseded() const { return superseded_; }

 private:
  struct Queue {
    std::uint32_t subscription_id = 0;
    std::uint32_t channel_id = 0;
    std::size_t depth = 1;
    std::deque<std::vector<std::uint8_t>> frames;
  };
  std::size_t stream_depth_;
  std::vector<Queue> queues_;  // one a subscription
  std::size_t next_ = 0;       // round-robin position in queues_
  std::vector<std::uint8_t> time_;
  bool time_waiting_ = false;
  std::map<std::uint32_t, std::uint64_t> drops_;
  std::uint64_t superseded_ = 0;
  void keep_spare(std::vector<std::uint8_t>&& frame);
  // Buffers of sent and unsubscribed frames, reused (at most stream_depth of them).
  std::vector<std::vector<std::uint8_t>> spare_;
};

}  // namespace servo::live
