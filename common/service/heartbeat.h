#pragma once
#include <atomic>
#include <mutex>
#include <string>
#include <thread>

#include "dds/participant.h"
#include "dds/topics.h"
#include "dds/writer.h"
#include "idl/ServiceStatus.h"

namespace servo::service {

inline constexpr const char* kServiceStatusTopic = dds::topics::kServiceStatus;

// Publishes this process's ServiceStatus every 200 ms from its own thread,
// so a service announces itself while it waits and while it runs. The
// control thread only stores to atomics.
class Heartbeat {
 public:
  Heartbeat(dds::Participant& participant, const std::string& name);
  ~Heartbeat();

  // Also tells systemd (Type=notify units) that the service is up.
  void set_ready(bool ready);
  void set_cycle(unsigned long long cycle) { cycle_ = cycle; }
  void set_deadline_misses(unsigned long misses) { misses_ = misses; }
  void set_detail(const std::string& detail);
  // Publishes now (e.g. the final "done" before exit).
  void publish_now();

 private:
  void run();

  dds::Writer<ServiceStatus> writer_;
  std::string name_;
  std::atomic<bool> ready_{false};
  std::atomic<unsigned long long> cycle_{0};
  std::atomic<unsigned long> misses_{0};
  std::mutex detail_mutex_;
  std::string detail_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace servo::service
