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

}  // namespace servo::runtime
