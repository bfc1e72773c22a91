#include "components/control_cycle.h"

#include <stdexcept>

namespace servo::components {

ControlCycle::ControlCycle(ObserverComponent observer, std::vector<ControllerComponent> controllers,
                           int compensation_delay_cycles)
    : observer_(std::move(observer)), controllers_(std::move(controllers)) {
  if (controllers_.empty() ||
      controllers_.size() > static_cast<std::size_t>(supervision::kMaxControllers))
    throw std::invalid_argument("a cycle runs 1 to 8 controllers");
  if (compensation_delay_cycles != 0 && compensation_delay_cycles != 1)
    throw std::invalid_argument("the compensation delay is 0 or 1 cycles");
  estimate_first_ = compensation_delay_cycles == 0;
}

void ControlCycle::step(const RigSample& rig, const ReferenceMessage& reference,
                        const SupervisorStatusSample* status, ControlCycleOutputs& out) {
  ControllerCycleInputs in;
  in.rig = rig;
  in.reference = &reference;
  in.status = status;
  // The estimate of this cycle (delay 0) or of the previous one, as the
  // services use them.
  if (estimate_first_) {
    out.estimate = observer_.step(rig);
    in.estimate = &out.estimate;
  } else {
    in.estimate = have_previous_ ? &previous_estimate_ : nullptr;
  }
  for (std::size_t i = 0; i < controllers_.size(); ++i)
    out.output_present[i] = controllers_[i].step(in, out.outputs[i]);
  if (!estimate_first_) out.estimate = observer_.step(rig);
  previous_estimate_ = out.estimate;
  have_previous_ = true;
}

}  // namespace servo::components
