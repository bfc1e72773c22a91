#pragma once
#include <string>
#include <vector>

#include "control/cascade_controller.h"
#include "experiment/experiment_config.h"
#include "experiment/scores.h"

namespace servo::experiment {

// The paper comparisons made clean, each one changing one thing:
//  - feso_timing: which measurement the FESO injects (previous or newest)
//    and how many cycles its estimate waits before compensating (1 or 0);
//  - b0_speed_loop: FESO off against on, b0 as the observer file gives it
//    against b0 matched to the nominal rig's b (eq. 4), with the file's
//    speed loop (P) and with integral action (PI), for each FESO timing;
//  - position_period (closed loop): the DSFTSC at 5-40 ms with the
//    parameter box derived for that period (from the file's varpi and from
//    varpi = 100 /s) and the initial estimate derived for it.
struct ComparisonRow {
  std::string group;
  std::string variant;
  Score score;  // id: the controller (or cm / cm_feso)
};

struct Comparisons {
  std::string experiment;
  std::vector<ComparisonRow> rows;
};

// b of eq. (4) for the nominal rig: c_t c_s n / (J_m J_d).
double matched_b0(const ExperimentConfig& e);

// The integral gain of the PI variant: the one of the file's proportional
// baseline (the industry cascade's speed loop) when it has one, else 1.6 A/rad.
double comparison_speed_ki(const ExperimentConfig& e);

// `c` at another position period, with the box derived from `varpi` (the
// file's interval otherwise kept) and the initial estimate of the
// proportional speed loop's plant at that period (characteristic_model_prior),
// clipped into the box. `prior_clipped` says whether the clip moved it.
CascadeParameters at_position_period(const CascadeParameters& c, double period, double base_period,
                                     double varpi, bool* prior_clipped);

// Runs every comparison that applies to the experiment's kind (closed loop
// or modeling); an open-loop current experiment has none.
Comparisons run_comparisons(const ExperimentConfig& e);

// One table a group, fixed width, for the terminal.
std::string format_comparisons(const Comparisons& c);
// {"experiment": NAME, "comparisons": [{"group", "variant", "controller", ...scores}]}
void write_comparisons_json(const std::string& path, const Comparisons& c);

}  // namespace servo::experiment
