#pragma once
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "experiment/experiment_config.h"
#include "experiment/trace_row.h"

namespace servo::experiment {

// Named figures of one run, in the order they are reported.
struct Score {
  std::string id;
  std::vector<std::pair<std::string, double>> values;
  // Who drove the run, as (first cycle, controller), when it was not `id`
  // alone (a switch): the figures are then partly another controller's.
  std::vector<std::pair<std::uint64_t, std::string>> driven_by;
  double get(const std::string& name) const;  // NaN when absent
};

// rmse/mae in degrees and radians, and for steps settling time, SMAE, DMAE.
Score score_tracking(const ExperimentConfig& e, const std::string& id, const Trace& trace);
// The characteristic model's one-step prediction error (cm_error_*), the paper's
// modeling error of the model run free on the same input (cm_output_error_*)
// and the final estimates.
Score score_modeling(const ExperimentConfig& e, const std::string& id, const Trace& trace);

// {"experiment": NAME, "controllers": {ID: {...}}}; a run with driven_by
// also has "driven_by": [{"from_cycle": K, "controller": ID}, ...].
void write_metrics_json(const std::string& path, const std::string& experiment,
                        const std::vector<Score>& scores);
// A fixed-width table for the terminal.
std::string format_table(const std::string& experiment, const std::vector<Score>& scores);

}  // namespace servo::experiment
