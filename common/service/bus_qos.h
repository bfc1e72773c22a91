#pragma once
#include "dds/qos.h"
#include "service/system_config.h"

namespace servo::service {

// The QoS of every per-cycle topic (RigState, Reference, DisturbanceEstimate,
// ControllerOutput, DriveCommand, SupervisorStatus): volatile with a short
// keep-last history. Lockstep is reliable: a lost sample would stall the
// system. Real-time is best effort: a sample is worth something only in its
// own period, and reliable delivery's acknowledgements cost every writer
// CPU time that a 2-core machine running seven processes at 1 kHz lacks.
inline dds::EndpointQos bus_qos(SystemConfig::Mode mode, int depth = 8) {
  dds::EndpointQos q;
  q.depth = depth;
  q.reliability = mode == SystemConfig::Mode::kLockstep ? dds::Reliability::kReliable
                                                        : dds::Reliability::kBestEffort;
  return q;
}

}  // namespace servo::service
