#pragma once

#include <chrono>
#include <string>

namespace servo::runtime {

// sd_notify(3) messages to the service manager. Without libsystemd at build
// time, or when not started by systemd (no $NOTIFY_SOCKET), they do nothing.
bool systemd_support_compiled();
void notify_ready();
void notify_stopping();
void notify_watchdog();
void notify_status(const std::string& status);
// The watchdog interval systemd asked for (WatchdogSec=), zero when none:
// call notify_watchdog() at least twice an interval.
std::chrono::microseconds watchdog_interval();

// Decides when a service may tell systemd's watchdog it is alive (WATCHDOG=1).
// A thread beside the service's loop asks it on every tick with a progress
// counter that only the loop advances (a cycle done, or a wait for input
// that ended and was noted). Before the service is ready it always pings:
// startup is bounded by TimeoutStartSec instead. Once ready, it pings only
// if the counter moved since the last ping, so a loop that hangs while the
// asking thread still runs stops the pings and systemd kills the process.
class WatchdogGate {
 public:
  bool should_ping(bool ready, unsigned long long progress) {
    if (!ready || !pinged_ || progress != last_progress_) {
      pinged_ = true;
      last_progress_ = progress;
      return true;
    }
    return false;
  }

 private:
  bool pinged_ = false;
  unsigned long long last_progress_ = 0;
};

}  // namespace servo::runtime
