#pragma once
#include "experiment/experiment_config.h"
#include "experiment/trace_row.h"

namespace servo::experiment {

// Section 4.3: the speed loop follows the speed input while the
// characteristic model is identified on (theta_d, w_md) with the adaptation
// law (no switching surface in open loop: varsigma = 0). With `compensate`
// the FESO's u_c is added to the current command. Each row holds both
// modeling errors: the one-step prediction error and the plant output minus
// the characteristic model run free on the same input (the paper's).
Trace run_modeling(const ExperimentConfig& e, bool compensate);

// The bare rig on the experiment's current profile.
Trace run_open_loop_current(const ExperimentConfig& e);

}  // namespace servo::experiment
