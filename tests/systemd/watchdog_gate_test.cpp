#include <gtest/gtest.h>

#include "runtime/systemd_notify.h"

namespace servo::runtime {
namespace {

TEST(WatchdogGate, PingsEveryTickWhileStarting) {
  WatchdogGate gate;
  // Startup is bounded by TimeoutStartSec: the loop has not begun.
  for (int i = 0; i < 5; ++i) EXPECT_TRUE(gate.should_ping(false, 0));
}

TEST(WatchdogGate, OnceReadyPingsOnlyWhenTheLoopMoved) {
  WatchdogGate gate;
  EXPECT_TRUE(gate.should_ping(true, 10));  // the first tick after ready
  EXPECT_FALSE(gate.should_ping(true, 10));
  EXPECT_FALSE(gate.should_ping(true, 10));
  EXPECT_TRUE(gate.should_ping(true, 11));
  EXPECT_FALSE(gate.should_ping(true, 11));
  EXPECT_TRUE(gate.should_ping(true, 500));
}

TEST(WatchdogGate, AHungLoopStopsThePings) {
  WatchdogGate gate;
  unsigned long long progress = 0;
  int pings = 0;
  for (int tick = 0; tick < 100; ++tick) {
    if (tick < 50) progress += 200;  // the loop runs, then hangs at tick 50
    if (gate.should_ping(true, progress)) ++pings;
  }
  EXPECT_EQ(pings, 50);
}

}  // namespace
}  // namespace servo::runtime
