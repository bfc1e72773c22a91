// One servo topic as servo-foxglove advertises it: the channel of foxglove.websocket.v1 (id,
// topic, encoding "cdr", the OMG IDL schema of idl/ by its scoped type name) and how a client's
// queue for it behaves when the client reads slower than the bus.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace servo::live {

enum class QueuePolicy {
  // State (SupervisorStatus, ServiceStatus, OperatorCommand): only the newest sample waits, so a
  // client that falls behind still sees the current state as soon as it reads again.
  kKeepLatest,
  // Streams (the per-cycle signals): a bounded queue; when it is full the oldest sample goes and
  // is counted, so the client sees a gap, never a stale backlog.
  kDropOldest,
};

// State topics are kept latest; every other topic is a stream.
QueuePolicy queue_policy_for(std::string_view topic);
const char* policy_name(QueuePolicy policy);

struct LiveChannel {
  std::uint32_t id = 0;
  std::string topic;
  std::uint16_t schema_id = 0;  // the sink's, as add_channel takes it
  std::string schema_name;      // "servo::RigState"
  std::string schema_text;      // the IDL file, verbatim
  QueuePolicy policy = QueuePolicy::kDropOldest;
};

}  // namespace servo::live
