#pragma once

#include <string>

namespace servo::runtime {

struct RealtimeOptions {
  // SCHED_FIFO priority 1..99 for the calling thread; 0 leaves its scheduling alone.
  int fifo_priority = 80;
  // mlockall(MCL_CURRENT | MCL_FUTURE) for the whole process, then prefault
  // the calling thread's stack, so page faults cannot stall the loop.
  bool lock_memory = true;
  // prctl(PR_SET_TIMERSLACK, 1) for the calling thread: wakeups on time, not 50 us late.
  bool minimal_timer_slack = true;
};

// What was actually applied; anything refused was logged once (per process
// and kind) with the reason and the fix, and is simply not in effect.
struct RealtimeResult {
  bool fifo_scheduling = false;
  bool memory_locked = false;
  bool timer_slack_minimal = false;

  std::string describe() const;
};

// Makes the calling thread (and, for memory locking, the process) as
// real-time as the OS allows. Never throws, never aborts.
RealtimeResult make_current_thread_realtime(const RealtimeOptions& options = {});

// Puts the calling thread back on the normal scheduler (SCHED_OTHER), e.g.
// after it created a participant whose threads were to inherit a priority
// the thread itself must not keep. Never throws.
void make_current_thread_normal();

}  // namespace servo::runtime
