#pragma once
#include <atomic>
#include <mutex>
#include <string>
#include <thread>

#include "dds/participant.h"
#include "dds/qos.h"
#include "dds/topics.h"
#include "dds/writer.h"
#include "idl/ServiceStatus.h"
#include "runtime/systemd_notify.h"

namespace servo::service {

inline constexpr const char* kServiceStatusTopic = dds::topics::kServiceStatus;

// The QoS of the ServiceStatus topic, for the heartbeat's writer and the roster's readers.
dds::EndpointQos service_status_qos(int depth,
                                    dds::Reliability reliability = dds::Reliability::kReliable);

// Publishes this process's ServiceStatus every 200 ms from its own thread,
// so a service announces itself while it waits and while it runs. The
// control thread only stores to atomics.
//
// Under systemd the same thread feeds the unit's watchdog (WatchdogSec=):
// WATCHDOG=1 goes out on a tick only when the service's loop has made
// progress since the previous ping, i.e. set_cycle() moved the cycle or
// note_waiting() recorded a wait that ended without input. A loop stuck in
// a computation or a deadlock therefore stops the pings, and systemd kills
// and restarts the service. It also sends STATUS= ("<name>: <state>, cycle
// N[, detail]") once a second when it changed.
class Heartbeat {
 public:
  Heartbeat(dds::Participant& participant, const std::string& name);
  ~Heartbeat();

  // Also tells systemd (Type=notify units) that the service is up.
  void set_ready(bool ready);
  void set_cycle(unsigned long long cycle) { cycle_ = cycle; }
  // The loop turned without a cycle to do (its wait for input timed out):
  // legitimate waiting, e.g. for a rig that is restarting. Keeps the
  // watchdog fed; a service whose loop can wait must call it on each turn.
  void note_waiting() { waits_.fetch_add(1, std::memory_order_relaxed); }
  void set_deadline_misses(unsigned long misses) { misses_ = misses; }
  // Shown in ServiceStatus.detail and in systemd's STATUS= (e.g. the
  // supervisor's state).
  void set_detail(const std::string& detail);
  // Publishes now (e.g. the final "done" before exit).
  void publish_now();

 private:
  void run();
  void feed_systemd();
  std::string systemd_status();

  dds::Writer<ServiceStatus> writer_;
  std::string name_;
  std::atomic<bool> ready_{false};
  std::atomic<unsigned long long> cycle_{0};
  std::atomic<unsigned long long> waits_{0};
  std::atomic<unsigned long> misses_{0};
  std::mutex detail_mutex_;
  std::string detail_;
  std::atomic<bool> stop_{false};
  // Used by the heartbeat thread only.
  runtime::WatchdogGate watchdog_gate_;
  bool watchdog_enabled_ = false;
  std::string last_status_;
  int ticks_since_status_ = 0;
  std::thread thread_;
};

}  // namespace servo::service
