#include "service/service_roster.h"

#include "service/heartbeat.h"

namespace servo::service {

namespace {
dds::EndpointQos roster_qos() {
  dds::EndpointQos q;
  q.depth = 64;
  return q;
}
}  // namespace

ServiceRoster::ServiceRoster(dds::Participant& participant)
    : reader_(participant, kServiceStatusTopic, roster_qos()) {}

void ServiceRoster::poll() {
  ServiceStatus s;
  while (reader_.take(s)) latest_[s.name().to_string()] = s;
}

bool ServiceRoster::wait_ready(const std::vector<std::string>& names,
                               std::chrono::nanoseconds timeout,
                               std::vector<std::string>* missing) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (true) {
    poll();
    std::vector<std::string> absent;
    for (const auto& n : names) {
      const auto it = latest_.find(n);
      if (it == latest_.end() || !it->second.ready()) absent.push_back(n);
    }
    if (missing) *missing = absent;
    if (absent.empty()) return true;
    if (std::chrono::steady_clock::now() >= deadline) return false;
    ServiceStatus s;
    if (reader_.wait_take(s, std::chrono::milliseconds(50))) latest_[s.name().to_string()] = s;
  }
}

}  // namespace servo::service
