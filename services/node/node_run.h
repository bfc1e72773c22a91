#pragma once
#include <atomic>
#include <memory>
#include <thread>
#include <vector>

#include "components/node_cycle.h"
#include "components/stop_on_exit.h"
#include "dds/reader.h"
#include "idl/OperatorCommand.h"
#include "node_configuration.h"
#include "node_publisher.h"
#include "node_trace.h"
#include "runtime/spsc_ring.h"
#include "service/heartbeat.h"
#include "service/service_args.h"
#include "service/service_process.h"
#include "service/service_roster.h"
#include "service/supervisor_log.h"

namespace servo::node {

// An operator command as the control thread takes it: fixed size.
struct OperatorMail {
  supervision::OperatorAction action = supervision::OperatorAction::kNone;
  supervision::ControllerId controller;
};

// One run of servo-node, in its steps: the DDS side (every hosted
// service's heartbeat, the publisher, the operator's reader, the trace),
// the cycle, the publisher thread that publishes, traces and logs every
// record, the control loop (lockstep, or real time on the rig's period),
// and the end (the drive released, the queue drained, the trace closed).
// The control thread never logs, never waits on DDS and allocates nothing
// in its cycle.
class NodeRun {
 public:
  NodeRun(const char* program, const service::ServiceArgs& args, const NodeConfiguration& c,
          components::Rig& rig);
  NodeRun(const NodeRun&) = delete;
  NodeRun& operator=(const NodeRun&) = delete;

  // The whole run; the process's exit status.
  int run();

 private:
  // --wait-for: that service ready before cycle 0.
  bool wait_for_service();
  // The publisher thread's loop: records to the topics, the trace and the
  // log; operator commands to the control thread's mailbox.
  void publish_records();
  // This cycle's request: the operator's, or the stop after SIGTERM.
  supervision::OperatorRequest operator_request();
  void run_lockstep();
  void run_real_time();
  // After the last cycle: the drive released, the records drained.
  void release_and_drain();
  // The closing reports, the trace closed, the heartbeats told "done".
  int finish();

  const char* program_;
  const service::ServiceArgs& args_;
  const NodeConfiguration& c_;
  components::Rig& rig_;
  const bool lockstep_;
  const long cycles_;
  std::unique_ptr<NodeTrace> trace_;
  service::ServiceProcess process_;
  NodePublisher publisher_;
  dds::Reader<OperatorCommand> operator_reader_;
  service::ServiceRoster roster_;
  // The node answers for every service it hosts: the start barrier of
  // servo-launch and servoctl list see the usual roster.
  std::vector<std::unique_ptr<service::Heartbeat>> hosted_;
  components::NodeCycle cycle_;
  // A second of cycles: the publisher may stall that long before a cycle
  // is dropped from the topics (counted); the cycle itself never waits in
  // real time.
  runtime::SpscRing<components::NodeCycleRecord> records_{1024};
  runtime::SpscRing<OperatorMail> mailbox_{16};
  std::atomic<bool> control_done_{false};
  std::atomic<unsigned long> dropped_{0};
  // The control thread never logs: what its supervisor decided is logged by
  // the publisher thread from the records, as servo-supervisor logs it.
  service::SupervisorLog log_;
  OperatorMail mail_;
  supervision::ControllerId requested_;
  // SIGTERM: the supervisor stops the motor before the node lets go of it.
  components::StopOnExit stop_on_exit_;
  std::thread publisher_thread_;
};

}  // namespace servo::node
