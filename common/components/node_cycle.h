#pragma once
#include <array>
#include <memory>
#include <vector>

#include "components/control_cycle.h"
#include "components/rig.h"
#include "components/supervisor_component.h"

namespace servo::components {

// Everything one cycle of servo-node exchanged: what the services publish
// on their topics for cycle k. Fixed size, copied into the publisher's
// queue as a whole.
struct NodeCycleRecord {
  RigSample rig;
  DriveStatus drive;
  std::uint32_t deadline_misses = 0;  // the real-time loop's, up to this cycle
  double command_latency_us = 0.0;    // of the previous cycle, 0 in lockstep
  ReferenceMessage reference;         // Reference(k)
  ControlCycleOutputs control;        // the observer's estimate of k, every controller's output
  int controller_count = 0;
  DriveCommandSample command;
  SupervisorStatusSample status;
  SupervisorEvents events;  // what the supervisor decided, for the log
};

// The cycle of servo-node: the components of every service called in the
// order the services run over DDS, with no DDS in between:
//   rig sample k -> ControlCycle (every controller on Reference(k), the
//   estimate of k - 1 and the status after k - 1; the observer on sample k)
//   -> supervisor -> rig
// (with a compensation delay of 0 the observer runs before the controllers).
// Every sample a controller gets is the one its service would wait for, so
// a lockstep run over DDS and this cycle compute the same numbers. Pure:
// no DDS, clocks or I/O, and step() allocates nothing.
class NodeCycle {
 public:
  // compensation_delay_cycles (the observer file's): 1, the controllers of
  // cycle k use the estimate of k - 1, as over DDS; 0, the observer runs
  // first and they use the estimate of k (in one process it costs the
  // cycle only the observer's step).
  NodeCycle(Rig& rig, ObserverComponent observer, std::vector<ControllerComponent> controllers,
            SupervisorComponent supervisor, int compensation_delay_cycles = 1);

  // One cycle; `request` is the operator's, applied at this cycle boundary.
  const NodeCycleRecord& step(const supervision::OperatorRequest& request);
  const NodeCycleRecord& last() const { return record_; }
  std::uint64_t next_cycle() const { return rig_.next_cycle(); }
  const SupervisorComponent& supervisor() const { return supervisor_; }
  // The release-to-command latency and deadline misses the rig reports in
  // the next RigState, set by the real-time loop around step().
  void set_timing(std::uint32_t deadline_misses, double command_latency_us);

 private:
  Rig& rig_;
  ControlCycle control_;
  SupervisorComponent supervisor_;
  NodeCycleRecord record_;
  bool have_previous_ = false;
  SupervisorStatusSample previous_status_;
  ReferenceMessage next_reference_;
  bool have_next_reference_ = false;
  std::uint32_t deadline_misses_ = 0;
  double command_latency_us_ = 0.0;
};

}  // namespace servo::components
