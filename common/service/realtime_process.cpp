#include "service/realtime_process.h"

#include "runtime/realtime.h"

namespace servo::service {

void prepare_dds_threads(const SystemConfig& system) {
  if (system.mode != SystemConfig::Mode::kRealtime || system.dds_thread_priority <= 0) return;
  runtime::RealtimeOptions dds;
  dds.fifo_priority = system.dds_thread_priority;
  dds.lock_memory = false;
  dds.minimal_timer_slack = true;
  runtime::make_current_thread_realtime(dds);
}

void enter_control_loop(const SystemConfig& system) {
  if (system.mode == SystemConfig::Mode::kRealtime)
    runtime::make_current_thread_realtime(system.realtime);
}

}  // namespace servo::service
