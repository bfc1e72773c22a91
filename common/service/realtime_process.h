#pragma once
#include "service/system_config.h"

namespace servo::service {

// Call before creating the participant: in real-time mode with
// dds_thread_priority set, the calling thread takes that SCHED_FIFO priority
// so that the threads Fast DDS then creates inherit it. No effect otherwise.
void prepare_dds_threads(const SystemConfig& system);

// Call on the control thread once it is about to loop: in real-time mode it
// takes the system's fifo_priority, timer slack and memory locking.
void enter_control_loop(const SystemConfig& system);

}  // namespace servo::service
