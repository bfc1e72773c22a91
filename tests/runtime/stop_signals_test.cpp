#include <signal.h>

#include <chrono>

#include <gtest/gtest.h>

#include "runtime/stop_signals.h"

namespace servo::runtime {
namespace {

using namespace std::chrono_literals;

// One test: the flag is process-wide and never resets.
TEST(StopSignals, SigtermSetsTheStopFlag) {
  install_stop_signal_handlers();
  EXPECT_FALSE(stop_requested());
  EXPECT_FALSE(wait_for_stop(20ms));
  ASSERT_EQ(::raise(SIGTERM), 0);  // the process survives: the handler caught it
  EXPECT_TRUE(stop_requested());
  EXPECT_TRUE(stop_flag().load());
  EXPECT_EQ(stop_signal(), SIGTERM);
  EXPECT_TRUE(wait_for_stop(1s));
}

}  // namespace
}  // namespace servo::runtime
