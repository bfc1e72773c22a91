#pragma once
#include <chrono>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "dds/participant.h"
#include "dds/reader.h"
#include "idl/ServiceStatus.h"

namespace servo::service {

// Listens to every service's heartbeat: who is up, who is ready.
class ServiceRoster {
 public:
  explicit ServiceRoster(dds::Participant& participant);

  // Drains the heartbeats received so far.
  void poll();
  // True once every name has reported ready; `missing` gets the rest.
  bool wait_ready(const std::vector<std::string>& names, std::chrono::nanoseconds timeout,
                  std::vector<std::string>* missing);
  std::map<std::string, ServiceStatus> latest() const { return latest_; }

 private:
  dds::Reader<ServiceStatus> reader_;
  std::map<std::string, ServiceStatus> latest_;
};

}  // namespace servo::service
