#include "service/heartbeat.h"

#include <unistd.h>

#include <chrono>

#include "runtime/systemd_notify.h"

namespace servo::service {

namespace {
dds::EndpointQos heartbeat_qos() {
  dds::EndpointQos q;
  q.depth = 4;
  return q;
}
}  // namespace

Heartbeat::Heartbeat(dds::Participant& participant, const std::string& name)
    : writer_(participant, kServiceStatusTopic, heartbeat_qos()), name_(name) {
  thread_ = std::thread([this] { run(); });
}

Heartbeat::~Heartbeat() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
}

void Heartbeat::set_ready(bool ready) {
  ready_ = ready;
  if (ready) runtime::notify_ready();
}

void Heartbeat::set_detail(const std::string& detail) {
  std::lock_guard<std::mutex> lock(detail_mutex_);
  detail_ = detail.substr(0, 96);
}

void Heartbeat::publish_now() {
  ServiceStatus s;
  s.name(name_.substr(0, 48));
  s.pid(static_cast<int32_t>(::getpid()));
  s.ready(ready_);
  s.cycle(cycle_);
  s.deadline_misses(static_cast<uint32_t>(misses_));
  {
    std::lock_guard<std::mutex> lock(detail_mutex_);
    s.detail(detail_);
  }
  writer_.write(s);
}

void Heartbeat::run() {
  while (!stop_) {
    publish_now();
    for (int i = 0; i < 20 && !stop_; ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

}  // namespace servo::service
