#pragma once
#include <memory>
#include <string>
#include <vector>

#include "components/node_cycle.h"
#include "dds/participant.h"
#include "dds/writer.h"
#include "idl/ControllerOutput.h"
#include "idl/DisturbanceEstimate.h"
#include "idl/DriveCommand.h"
#include "idl/Reference.h"
#include "idl/RigState.h"
#include "idl/SupervisorStatus.h"
#include "service/system_config.h"
#include "wire/trace_session.h"

namespace servo::node {

// Every topic the per-process services publish, from servo-node: each
// record of the cycle becomes RigState, DisturbanceEstimate, Reference,
// each ControllerOutput, DriveCommand and SupervisorStatus, with the names,
// types and QoS of today. Runs on the publisher thread, never on the
// control thread. Optionally records the same samples to MCAP.
class NodePublisher {
 public:
  NodePublisher(dds::Participant& participant, const service::SystemConfig& system,
                const dds::EndpointQos& qos);

  void set_trace(wire::TraceSession* session) { trace_ = session; }
  void publish(const components::NodeCycleRecord& record);
  // Reliable writers: true once every reader acknowledged what was written.
  bool wait_acknowledged(std::chrono::nanoseconds timeout);
  // Readers matched on the RigState writer (the tools listening).
  int rig_state_readers() const { return rig_state_.matched_readers(); }

 private:
  dds::Writer<RigState> rig_state_;
  dds::Writer<DisturbanceEstimate> estimate_;
  dds::Writer<Reference> reference_;
  std::vector<std::unique_ptr<dds::Writer<ControllerOutput>>> outputs_;
  dds::Writer<DriveCommand> command_;
  dds::Writer<SupervisorStatus> status_;
  wire::TraceSession* trace_ = nullptr;
};

}  // namespace servo::node
