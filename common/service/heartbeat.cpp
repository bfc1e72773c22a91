#include "service/heartbeat.h"

#include <unistd.h>

#include <chrono>

namespace servo::service {

dds::EndpointQos service_status_qos(int depth, dds::Reliability reliability) {
  dds::EndpointQos q;
  q.reliability = reliability;
  q.depth = depth;
  return q;
}

namespace {
constexpr auto kTick = std::chrono::milliseconds(10);
constexpr int kTicksPerPublish = 20;    // 200 ms
constexpr int kPublishesPerStatus = 5;  // STATUS= at most once a second
}  // namespace

Heartbeat::Heartbeat(dds::Participant& participant, const std::string& name)
    : writer_(participant, kServiceStatusTopic, service_status_qos(4)), name_(name) {
  watchdog_enabled_ = runtime::watchdog_interval().count() > 0;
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

std::string Heartbeat::systemd_status() {
  std::string status =
      name_ + ": " + (ready_ ? "ready" : "starting") + ", cycle " + std::to_string(cycle_.load());
  std::lock_guard<std::mutex> lock(detail_mutex_);
  if (!detail_.empty()) status += ", " + detail_;
  return status;
}

void Heartbeat::feed_systemd() {
  // The cycle and the noted waits together: either moving is the loop moving.
  const unsigned long long progress = cycle_.load() + waits_.load(std::memory_order_relaxed);
  if (watchdog_enabled_ && watchdog_gate_.should_ping(ready_, progress)) runtime::notify_watchdog();
  if (++ticks_since_status_ >= kPublishesPerStatus) {
    ticks_since_status_ = 0;
    std::string status = systemd_status();
    if (status != last_status_) {
      runtime::notify_status(status);
      last_status_ = std::move(status);
    }
  }
}

void Heartbeat::run() {
  while (!stop_) {
    publish_now();
    feed_systemd();
    for (int i = 0; i < kTicksPerPublish && !stop_; ++i) std::this_thread::sleep_for(kTick);
  }
  runtime::notify_stopping();
}

}  // namespace servo::service
