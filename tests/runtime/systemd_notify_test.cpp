#include <cstdlib>

#include <gtest/gtest.h>

#include "runtime/systemd_notify.h"

namespace servo::runtime {
namespace {

TEST(SystemdNotify, HarmlessOutsideSystemd) {
  ::unsetenv("NOTIFY_SOCKET");
  ::unsetenv("WATCHDOG_USEC");
  notify_ready();
  notify_status("testing");
  notify_watchdog();
  notify_stopping();
  EXPECT_EQ(watchdog_interval().count(), 0);
}

TEST(SystemdNotify, ReadsTheWatchdogInterval) {
  if (!systemd_support_compiled()) {
    GTEST_SKIP() << "built without libsystemd";
  }
  ::setenv("WATCHDOG_USEC", "500000", 1);
  ::unsetenv("WATCHDOG_PID");
  EXPECT_EQ(watchdog_interval().count(), 500000);
  ::unsetenv("WATCHDOG_USEC");
}

}  // namespace
}  // namespace servo::runtime
