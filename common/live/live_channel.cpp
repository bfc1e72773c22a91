#include "live/live_channel.h"

#include "dds/topics.h"

namespace servo::live {

QueuePolicy queue_policy_for(std::string_view topic) {
  namespace topics = servo::dds::topics;
  if (topic == topics::kSupervisorStatus || topic == topics::kServiceStatus ||
      topic == topics::kOperatorCommand)
    return QueuePolicy::kKeepLatest;
  return QueuePolicy::kDropOldest;
}

const char* policy_name(QueuePolicy policy) {
  return policy == QueuePolicy::kKeepLatest ? "keep-latest" : "drop-oldest";
}

}  // namespace servo::live
