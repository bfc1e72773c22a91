#pragma once
#include "service/system_config.h"

namespace servo::service {

// Where a process's work sits in the cycle. The critical path is the chain
// RigState -> controllers -> supervisor -> DriveCommand that must close
// within the period; work beside it (the observer, whose estimate is used a
// cycle later) runs below every thread on the path, and the watchers
// (servo-launch's collector, servo-recorder), which only listen, below that.
enum class CyclePath { kCritical, kBeside, kWatching };

// Call before creating the participant: in real-time mode with
// dds_thread_priority set, the calling thread takes that SCHED_FIFO priority
// (observer_priority beside the path, watcher_priority for a watcher) so
// that the threads Fast DDS then creates inherit it. A watcher puts its own
// thread back on the normal scheduler with runtime::make_current_thread_normal()
// once its participant and readers exist. No effect otherwise.
void prepare_dds_threads(const SystemConfig& system, CyclePath path = CyclePath::kCritical);

// Call on the control thread once it is about to loop: in real-time mode it
// takes the system's fifo_priority (observer_priority beside the path),
// timer slack and memory locking.
void enter_control_loop(const SystemConfig& system, CyclePath path = CyclePath::kCritical);

}  // namespace servo::service
