#include "runtime/realtime.h"

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include <spdlog/spdlog.h>

namespace servo::runtime {

namespace {

constexpr int kCapIpcLock = 14;  // linux/capability.h CAP_IPC_LOCK
constexpr std::size_t kPrefaultStackBytes = 64 * 1024;

// Each kind of refusal is reported once a process, however many threads ask.
void warn_once(std::atomic<bool>& warned, const std::string& message) {
  if (!warned.exchange(true)) {
    spdlog::warn("real-time setup: {}", message);
  }
}

bool has_effective_capability(int capability) {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("CapEff:", 0) == 0) {
      const unsigned long long mask = std::stoull(line.substr(7), nullptr, 16);
      return ((mask >> capability) & 1ULL) != 0;
    }
  }
  return false;
}

bool set_fifo(int priority) {
  static std::atomic<bool> warned{false};
  sched_param param{};
  param.sched_priority = priority;
  const int error = pthread_setschedparam(pthread_self(), SCHED_FIFO, &param);
  if (error != 0) {
    warn_once(warned, "SCHED_FIFO priority " + std::to_string(priority) + " refused (" +
                          std::strerror(error) +
                          "); running with normal scheduling. Grant CAP_SYS_NICE or an "
                          "RLIMIT_RTPRIO (systemd LimitRTPRIO=) to allow it.");
    return false;
  }
  return true;
}

// Touches the stack the loop will use so its pages are resident (and locked).
__attribute__((noinline)) void prefault_stack() {
  unsigned char stack[kPrefaultStackBytes];
  std::memset(stack, 0, sizeof(stack));
  // Keeps the compiler from eliding the otherwise dead writes.
  asm volatile("" : : "r"(stack) : "memory");
}

bool lock_memory() {
  static std::atomic<bool> warned{false};
  // With a finite RLIMIT_MEMLOCK, MCL_FUTURE can succeed now and make later
  // allocations fail once the limit is reached: only lock when unlimited.
  rlimit limit{};
  getrlimit(RLIMIT_MEMLOCK, &limit);
  if (limit.rlim_cur != RLIM_INFINITY && !has_effective_capability(kCapIpcLock)) {
    warn_once(warned, "memory not locked: RLIMIT_MEMLOCK is " + std::to_string(limit.rlim_cur) +
                          " bytes and CAP_IPC_LOCK is absent (later allocations could fail). "
                          "Set LimitMEMLOCK=infinity or grant CAP_IPC_LOCK.");
    return false;
  }
  if (mlockall(MCL_CURRENT | MCL_FUTURE) != 0) {
    warn_once(warned, std::string("mlockall refused (") + std::strerror(errno) +
                          "); pages may fault in the loop.");
    return false;
  }
  prefault_stack();
  return true;
}

bool set_minimal_timer_slack() {
  static std::atomic<bool> warned{false};
  if (prctl(PR_SET_TIMERSLACK, 1UL, 0UL, 0UL, 0UL) != 0) {
    warn_once(warned, std::string("PR_SET_TIMERSLACK refused (") + std::strerror(errno) +
                          "); wakeups may be up to 50 us late.");
    return false;
  }
  return true;
}

}  // namespace

std::string RealtimeResult::describe() const {
  std::ostringstream out;
  out << "SCHED_FIFO " << (fifo_scheduling ? "on" : "off") << ", memory locked "
      << (memory_locked ? "yes" : "no") << ", timer slack 1 ns "
      << (timer_slack_minimal ? "yes" : "no");
  return out.str();
}

RealtimeResult make_current_thread_realtime(const RealtimeOptions& options) {
  RealtimeResult result;
  // Memory first: a FIFO thread faulting in pages is the worse order.
  if (options.lock_memory) {
    result.memory_locked = lock_memory();
  }
  if (options.minimal_timer_slack) {
    result.timer_slack_minimal = set_minimal_timer_slack();
  }
  if (options.fifo_priority > 0) {
    result.fifo_scheduling = set_fifo(options.fifo_priority);
  }
  spdlog::info("real-time setup: {}", result.describe());
  return result;
}

void make_current_thread_normal() {
  sched_param param{};
  param.sched_priority = 0;
  pthread_setschedparam(pthread_self(), SCHED_OTHER, &param);
}

}  // namespace servo::runtime
