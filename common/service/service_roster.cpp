#include "service/service_roster.h"

#include "service/heartbeat.h"

namespace servo::service {

namespace {
// Room for a burst of every service's heartbeats between two polls.
constexpr int kRosterDepth = 64;
}  // namespace

ServiceRoster::ServiceRoster(dds::Participant& participant, dds::Reliability reliability)
    : reader_(participant, kServiceStatusTopic, service_status_qos(kRosterDepth, reliability)) {}

void ServiceRoster::poll() {
  ServiceStatus s;
  while (reader_.take(s)) latest_[s.name().to_string()] = s;
}

bool ServiceRoster::wait_for_heartbeat(std::chrono::nanoseconds timeout) {
  ServiceStatus s;
  if (!reader_.wait_take(s, timeout)) return false;
  latest_[s.name().to_string()] = s;
  return true;
}

bool ServiceRoster::wait_ready(const std::vector<std::string>& names,
                               std::chrono::nanoseconds timeout,
                               std::vector<std::string>* missing) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (true) {
    poll();
    std::vector<std::string> absent;
    for (const auto& n : names) {
      const ServiceStatus* s = find(n);
      if (!s || !s->ready()) absent.push_back(n);
    }
    if (missing) *missing = absent;
    if (absent.empty()) return true;
    if (std::chrono::steady_clock::now() >= deadline) return false;
    wait_for_heartbeat(std::chrono::milliseconds(50));
  }
}

const ServiceStatus* ServiceRoster::find(const std::string& name) const {
  const auto it = latest_.find(name);
  return it == latest_.end() ? nullptr : &it->second;
}

}  // namespace servo::service
