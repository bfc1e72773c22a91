#include "runtime/systemd_notify.h"

#if SERVO_HAVE_SYSTEMD
#include <systemd/sd-daemon.h>
#endif

namespace servo::runtime {

#if SERVO_HAVE_SYSTEMD

bool systemd_support_compiled() { return true; }
void notify_ready() { sd_notify(0, "READY=1"); }
void notify_stopping() { sd_notify(0, "STOPPING=1"); }
void notify_watchdog() { sd_notify(0, "WATCHDOG=1"); }
void notify_status(const std::string& status) { sd_notify(0, ("STATUS=" + status).c_str()); }
std::chrono::microseconds watchdog_interval() {
  uint64_t usec = 0;
  return std::chrono::microseconds(sd_watchdog_enabled(0, &usec) > 0 ? usec : 0);
}

#else

bool systemd_support_compiled() { return false; }
void notify_ready() {}
void notify_stopping() {}
void notify_watchdog() {}
void notify_status(const std::string&) {}
std::chrono::microseconds watchdog_interval() { return std::chrono::microseconds(0); }

#endif

}  // namespace servo::runtime
