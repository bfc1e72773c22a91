#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <sys/resource.h>

#include <thread>

#include <gtest/gtest.h>

#include "runtime/realtime.h"

namespace servo::runtime {
namespace {

// Runs in its own thread so whatever is granted does not leak into other tests.
RealtimeResult apply_in_thread(const RealtimeOptions& options, int* policy_seen,
                               unsigned long* slack_seen) {
  RealtimeResult result;
  std::thread worker([&] {
    result = make_current_thread_realtime(options);
    sched_param param{};
    pthread_getschedparam(pthread_self(), policy_seen, &param);
    *slack_seen = static_cast<unsigned long>(prctl(PR_GET_TIMERSLACK, 0, 0, 0, 0));
  });
  worker.join();
  if (result.memory_locked) {
    munlockall();
  }
  return result;
}

TEST(Realtime, ReportsWhatTheOsGranted) {
  int policy = -1;
  unsigned long slack = 0;
  const RealtimeResult result = apply_in_thread({}, &policy, &slack);
  // Granted or refused, the result must match the thread's real state.
  EXPECT_EQ(result.fifo_scheduling, policy == SCHED_FIFO);
  // Linux may report 0 for a SCHED_FIFO thread (it ignores slack there); 50 us is the default.
  EXPECT_EQ(result.timer_slack_minimal, slack <= 1);
  EXPECT_FALSE(result.describe().empty());
}

TEST(Realtime, RefusedPriorityDoesNotCrash) {
  // Drop the right to real-time priorities, so SCHED_FIFO must be refused
  // even for root... unless CAP_SYS_NICE overrides RLIMIT_RTPRIO.
  rlimit saved{};
  getrlimit(RLIMIT_RTPRIO, &saved);
  rlimit none{0, saved.rlim_max};
  setrlimit(RLIMIT_RTPRIO, &none);
  RealtimeOptions options;
  options.fifo_priority = 99;
  options.lock_memory = false;
  int policy = -1;
  unsigned long slack = 0;
  const RealtimeResult result = apply_in_thread(options, &policy, &slack);
  setrlimit(RLIMIT_RTPRIO, &saved);
  EXPECT_EQ(result.fifo_scheduling, policy == SCHED_FIFO);
  EXPECT_FALSE(result.memory_locked);
}

TEST(Realtime, NothingRequestedChangesNothing) {
  RealtimeOptions options;
  options.fifo_priority = 0;
  options.lock_memory = false;
  options.minimal_timer_slack = false;
  int policy = -1;
  unsigned long slack = 0;
  const RealtimeResult result = apply_in_thread(options, &policy, &slack);
  EXPECT_FALSE(result.fifo_scheduling);
  EXPECT_FALSE(result.memory_locked);
  EXPECT_FALSE(result.timer_slack_minimal);
  EXPECT_EQ(policy, SCHED_OTHER);
}

}  // namespace
}  // namespace servo::runtime
