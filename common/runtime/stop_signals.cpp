#include "runtime/stop_signals.h"

#include <signal.h>

#include <cstring>
#include <system_error>
#include <thread>

namespace servo::runtime {

namespace {

std::atomic<bool> g_stop{false};
std::atomic<int> g_signal{0};
static_assert(std::atomic<bool>::is_always_lock_free, "the signal handler needs a lock-free flag");
static_assert(std::atomic<int>::is_always_lock_free, "the signal handler needs a lock-free int");

extern "C" void on_stop_signal(int signal_number) {
  g_signal.store(signal_number, std::memory_order_relaxed);
  g_stop.store(true, std::memory_order_relaxed);
}

void install(int signal_number) {
  struct sigaction action;
  std::memset(&action, 0, sizeof(action));
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  // No SA_RESTART: a blocked sleep returns EINTR and sees the flag.
  action.sa_flags = SA_RESETHAND;
  if (sigaction(signal_number, &action, nullptr) != 0) {
    throw std::system_error(errno, std::generic_category(), "sigaction");
  }
}

}  // namespace

void install_stop_signal_handlers() {
  install(SIGINT);
  install(SIGTERM);
}

const std::atomic<bool>& stop_flag() { return g_stop; }

bool stop_requested() { return g_stop.load(std::memory_order_relaxed); }

void request_stop() { g_stop.store(true, std::memory_order_relaxed); }

int stop_signal() { return g_signal.load(std::memory_order_relaxed); }

bool wait_for_stop(std::chrono::nanoseconds timeout) {
  constexpr auto kPoll = std::chrono::milliseconds(10);
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!stop_requested()) {
    const auto now = std::chrono::steady_clock::now();
    if (now >= deadline) {
      return false;
    }
    std::this_thread::sleep_for(std::min<std::chrono::nanoseconds>(kPoll, deadline - now));
  }
  return true;
}

}  // namespace servo::runtime
