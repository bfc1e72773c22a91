#include "service/realtime_process.h"

#include "runtime/realtime.h"

namespace servo::service {

namespace {
bool beside_with_own_priority(const SystemConfig& system, CyclePath path) {
  return path == CyclePath::kBeside && system.observer_priority > 0;
}
}  // namespace

void prepare_dds_threads(const SystemConfig& system, CyclePath path) {
  if (system.mode != SystemConfig::Mode::kRealtime) return;
  runtime::RealtimeOptions dds;
  dds.fifo_priority = path == CyclePath::kWatching             ? system.watcher_priority
                      : beside_with_own_priority(system, path) ? system.observer_priority
                                                               : system.dds_thread_priority;
  if (dds.fifo_priority <= 0) return;
  dds.lock_memory = false;
  dds.minimal_timer_slack = true;
  runtime::make_current_thread_realtime(dds);
}

void enter_control_loop(const SystemConfig& system, CyclePath path) {
  if (system.mode != SystemConfig::Mode::kRealtime) return;
  runtime::RealtimeOptions options = system.realtime;
  if (beside_with_own_priority(system, path)) options.fifo_priority = system.observer_priority;
  runtime::make_current_thread_realtime(options);
}

}  // namespace servo::service
