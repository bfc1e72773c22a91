#include "node_publisher.h"

#include "dds/topics.h"
#include "wire/component_conversions.h"

namespace servo::node {

NodePublisher::NodePublisher(dds::Participant& participant, const service::SystemConfig& system,
                             const dds::EndpointQos& qos)
    : rig_state_(participant, dds::topics::kRigState, qos),
      estimate_(participant, dds::topics::kDisturbanceEstimate, qos),
      reference_(participant, dds::topics::kReference, qos),
      command_(participant, dds::topics::kDriveCommand, qos),
      status_(participant, dds::topics::kSupervisorStatus, qos) {
  for (const auto& id : system.controllers)
    outputs_.push_back(std::make_unique<dds::Writer<ControllerOutput>>(
        participant, dds::topics::controller_output(id), qos));
}

void NodePublisher::publish(const components::NodeCycleRecord& r) {
  // Log time in a trace: the sample's own time, as servo-recorder stores it.
  const std::uint64_t t = wire::to_nanoseconds(r.rig.time);
  const RigState state = wire::to_idl(r.rig, r.drive, r.deadline_misses, r.command_latency_us);
  rig_state_.write(state);
  const Reference reference = wire::to_idl(r.reference);
  reference_.write(reference);
  const DisturbanceEstimate estimate = wire::to_idl(r.control.estimate);
  estimate_.write(estimate);
  if (trace_) {
    trace_->record(state, t);
    trace_->record(reference, t);
    trace_->record(estimate, t);
  }
  for (int i = 0; i < r.controller_count; ++i) {
    if (!r.control.output_present[static_cast<std::size_t>(i)]) continue;
    const ControllerOutput output = wire::to_idl(r.control.outputs[static_cast<std::size_t>(i)]);
    outputs_[static_cast<std::size_t>(i)]->write(output);
    if (trace_) trace_->record(output, t);
  }
  const DriveCommand command = wire::to_idl(r.command);
  command_.write(command);
  const SupervisorStatus status = wire::to_idl(r.status);
  status_.write(status);
  if (trace_) {
    trace_->record(command, t);
    trace_->record(status, t);
  }
}

bool NodePublisher::wait_acknowledged(std::chrono::nanoseconds timeout) {
  bool ok = rig_state_.wait_acknowledged(timeout);
  ok = estimate_.wait_acknowledged(timeout) && ok;
  ok = reference_.wait_acknowledged(timeout) && ok;
  for (auto& o : outputs_) ok = o->wait_acknowledged(timeout) && ok;
  ok = command_.wait_acknowledged(timeout) && ok;
  ok = status_.wait_acknowledged(timeout) && ok;
  return ok;
}

}  // namespace servo::node
