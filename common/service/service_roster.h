#pragma once
#include <chrono>
#include <map>
#include <string>
#include <vector>

#include "dds/participant.h"
#include "dds/qos.h"
#include "dds/reader.h"
#include "idl/ServiceStatus.h"

namespace servo::service {

// Listens to every service's heartbeat: who is up, who is ready. The newest heartbeat of each
// service is kept. A service waiting for its peers reads reliably; a monitor (servoctl) reads
// best effort, which matches a reliable writer too and never holds one back.
class ServiceRoster {
 public:
  explicit ServiceRoster(dds::Participant& participant,
                         dds::Reliability reliability = dds::Reliability::kReliable);

  // Drains the heartbeats received so far.
  void poll();
  // Waits up to `timeout` for the next heartbeat and keeps it; false when none came.
  bool wait_for_heartbeat(std::chrono::nanoseconds timeout);
  // True once every name has reported ready; `missing` gets the rest.
  bool wait_ready(const std::vector<std::string>& names, std::chrono::nanoseconds timeout,
                  std::vector<std::string>* missing);
  // The newest heartbeat of `name`; nullptr when none was heard.
  const ServiceStatus* find(const std::string& name) const;
  const std::map<std::string, ServiceStatus>& latest() const { return latest_; }

 private:
  dds::Reader<ServiceStatus> reader_;
  std::map<std::string, ServiceStatus> latest_;
};

}  // namespace servo::service
