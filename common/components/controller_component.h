#pragma once
#include <string>

#include "components/cycle_samples.h"
#include "control/cascade_controller.h"
#include "control/rig_simulator.h"

namespace servo::components {

// Test-only misbehaviour of one instance, to exercise the supervisor.
struct ControllerFaultInjection {
  enum class Kind { kNone, kHugeCurrent, kNan };
  Kind kind = Kind::kNone;
  std::uint64_t from_cycle = 0;
  double current = 0.0;  // A, kHugeCurrent
};

// The newest samples a controller has for cycle k: the rig's of k, and for
// the others whatever arrived last (nullptr: none yet). Over DDS they may be
// late; in servo-node they are always those the cycle expects.
struct ControllerCycleInputs {
  RigSample rig;
  const ReferenceMessage* reference = nullptr;     // Reference(k) expected
  const EstimateSample* estimate = nullptr;        // estimate of k - 1 expected
  const SupervisorStatusSample* status = nullptr;  // status after k - 1 expected
};

// servo-controller's cycle: one cascade instance (a position law, the PI
// speed loop, the FESO compensation). It decides from the supervisor's
// status whether it drives this cycle: the driving instance adapts, the
// others shadow it with frozen estimates, and an instance that starts
// driving (start or switch) seeds itself from the measured state and the
// current the motor has, so the switch is bumpless.
class ControllerComponent {
 public:
  ControllerComponent(const CascadeParameters& p, double period,
                      const ControllerFaultInjection& fault = {});

  // False when there is nothing to compute (no Reference at all yet).
  bool step(const ControllerCycleInputs& in, ControllerOutputSample& out);

  const supervision::ControllerId& id() const { return id_; }
  bool driving() const { return was_driving_; }
  // The cycle the last seed happened at (start or switch), and its current.
  bool seeded_last_step() const { return seeded_last_step_; }

 private:
  CascadeController controller_;
  supervision::ControllerId id_;
  double period_;
  int position_period_cycles_;
  ControllerFaultInjection fault_;
  bool started_ = false;
  bool was_driving_ = false;
  bool seeded_last_step_ = false;
};

}  // namespace servo::components
