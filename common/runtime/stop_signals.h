#pragma once

#include <atomic>
#include <chrono>

namespace servo::runtime {

// SIGINT and SIGTERM set a process-wide stop flag (async-signal-safe: the
// handler only stores to a lock-free atomic) so loops can exit cleanly. The
// handlers reset themselves: a second signal terminates the process the
// default way, for a loop that does not stop.
void install_stop_signal_handlers();

const std::atomic<bool>& stop_flag();
bool stop_requested();
// Sets the flag from code, e.g. on a fatal error in another thread.
void request_stop();
// The signal that set the flag, 0 when none did.
int stop_signal();

// Sleeps until stop is requested or timeout passes; true when stop was requested.
bool wait_for_stop(std::chrono::nanoseconds timeout);

}  // namespace servo::runtime
