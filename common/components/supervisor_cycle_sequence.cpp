#include "components/supervisor_cycle_sequence.h"

namespace servo::components {

SupervisorCycleSequence::Plan SupervisorCycleSequence::on_sample(std::uint64_t k) const {
  Plan p;
  p.cycle = k;
  p.missing_from = k;
  if (!started_) return p;
  if (k > last_) {
    if (k - last_ - 1 < fill_limit_) p.missing_from = last_ + 1;
    return p;
  }
  p.drop = last_ - k < fill_limit_;
  return p;
}

}  // namespace servo::components
