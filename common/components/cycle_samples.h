#pragma once
#include <array>
#include <cstdint>

#include "control/cascade_controller.h"
#include "control/reference.h"
#include "supervision/controller_id.h"
#include "supervision/supervisor_decision.h"

namespace servo::components {

// The samples the components exchange, one struct a topic, as plain data:
// each carries its cycle and time, like the IDL message it maps onto
// (common/wire/component_conversions.h). Fixed size, so a cycle that
// passes them around never allocates.

// servo::DisturbanceEstimate.
struct EstimateSample {
  std::uint64_t cycle = 0;
  double time_s = 0.0;
  std::array<double, 5> z{};          // z1..z5
  double compensation_current = 0.0;  // -z5/b0, A
};

// servo::Reference.
struct ReferenceMessage {
  std::uint64_t cycle = 0;
  double time_s = 0.0;
  ReferenceSample value;
};

// servo::ControllerOutput.
struct ControllerOutputSample {
  std::uint64_t cycle = 0;
  double time_s = 0.0;
  supervision::ControllerId controller_id;
  ControlOutputs outputs;
  bool valid = true;
};

// servo::SupervisorStatus: the core's snapshot plus what the loop adds.
struct SupervisorStatusSample {
  supervision::SupervisorStatusSnapshot snapshot;
  // The state and controller in force from the next cycle (a controller
  // that starts or is switched to seeds itself on this sample).
  supervision::SupervisorState announced_state = supervision::SupervisorState::kIdle;
  supervision::ControllerId announced_controller;
  std::uint32_t deadline_misses = 0;
  double latency_min_us = 0.0, latency_median_us = 0.0, latency_p99_us = 0.0, latency_max_us = 0.0;
};

}  // namespace servo::components
