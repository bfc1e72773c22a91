#include "experiment/scores.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "control/metrics.h"
#include "control/units.h"
#include "experiment/json_file.h"

namespace servo::experiment {

double Score::get(const std::string& name) const {
  for (const auto& [k, v] : values)
    if (k == name) return v;
  return std::numeric_limits<double>::quiet_NaN();
}

Score score_tracking(const ExperimentConfig& e, const std::string& id, const Trace& trace) {
  ErrorStatistics stats;
  double trip_time = -1.0;
  std::vector<double> times, errors;
  times.reserve(trace.size());
  errors.reserve(trace.size());
  for (const TraceRow& r : trace) {
    times.push_back(r.t);
    errors.push_back(r.error);
    if (r.t >= e.metrics_from) stats.add(r.error);
    if (r.fault && trip_time < 0.0) trip_time = r.t;
  }
  Score s;
  s.id = id;
  s.values = {{"rmse_deg", units::rad_to_deg(stats.rmse())},
              {"mae_deg", units::rad_to_deg(stats.max_abs())},
              {"rmse_rad", stats.rmse()},
              {"mae_rad", stats.max_abs()}};
  if (e.step.enabled) {
    const double band = e.step.band_fraction * e.step.amplitude;
    const double settle = settling_time(times, errors, e.step.step_time, band, e.step.steady_to);
    const double smae = max_abs_error(times, errors, e.step.steady_from, e.step.steady_to);
    const double dmae = max_abs_error(times, errors, e.step.disturbed_from, e.step.disturbed_to);
    s.values.push_back({"settling_time_s", settle});
    s.values.push_back({"smae_deg", units::rad_to_deg(smae)});
    s.values.push_back({"dmae_deg", units::rad_to_deg(dmae)});
    s.values.push_back({"smae_rad", smae});
    s.values.push_back({"dmae_rad", dmae});
  }
  // A run the supervisor stopped is not a tracking result: say when.
  s.values.push_back({"fault_time_s", trip_time});
  return s;
}

Score score_modeling(const ExperimentConfig& e, const std::string& id, const Trace& trace) {
  const double to_deg = units::kDegPerRad / e.modeling.units.position_scale;
  ErrorStatistics all, output_all;
  double max_after = 0.0, sigma0_before = 0.0, sigma0_min_after = 0.0, output_max_after = 0.0;
  bool after_seen = false;
  for (const TraceRow& r : trace) {
    const double err = r.prediction_error * to_deg;
    const double output_err = r.model_output_error * to_deg;
    all.add(err);
    output_all.add(output_err);
    if (r.t >= e.modeling.error_after) {
      max_after = std::fmax(max_after, std::fabs(err));
      output_max_after = std::fmax(output_max_after, std::fabs(output_err));
      sigma0_min_after = after_seen ? std::fmin(sigma0_min_after, r.sigma0) : r.sigma0;
      after_seen = true;
    } else {
      sigma0_before = r.sigma0;
    }
  }
  Score s;
  s.id = id;
  const TraceRow last = trace.empty() ? TraceRow{} : trace.back();
  s.values = {{"cm_error_rms_deg", all.rmse()},
              {"cm_error_max_deg", all.max_abs()},
              {"cm_error_max_after_disturbance_deg", max_after},
              {"cm_output_error_rms_deg", output_all.rmse()},
              {"cm_output_error_max_deg", output_all.max_abs()},
              {"cm_output_error_max_after_disturbance_deg", output_max_after},
              {"rho1", last.rho1},
              {"rho2", last.rho2},
              {"sigma0", last.sigma0},
              {"sigma0_before_disturbance", sigma0_before},
              {"sigma0_min_after_disturbance", sigma0_min_after}};
  return s;
}

void write_metrics_json(const std::string& path, const std::string& experiment,
                        const std::vector<Score>& scores) {
  // ordered_json: the figures stay in the order they are reported.
  nlohmann::ordered_json doc;
  doc["experiment"] = experiment;
  doc["controllers"] = nlohmann::ordered_json::object();
  for (const Score& s : scores) {
    nlohmann::ordered_json& figures = doc["controllers"][s.id];
    figures = nlohmann::ordered_json::object();
    for (const auto& [name, v] : s.values) figures[name] = json_figure(v);
    if (s.driven_by.empty()) continue;
    figures["driven_by"] = nlohmann::ordered_json::array();
    for (const auto& [cycle, controller] : s.driven_by)
      figures["driven_by"].push_back({{"from_cycle", cycle}, {"controller", controller}});
  }
  write_json_file(path, doc);
}

std::string format_table(const std::string& experiment, const std::vector<Score>& scores) {
  std::ostringstream out;
  out << "experiment: " << experiment << "\n";
  if (scores.empty()) return out.str();
  char cell[64];
  std::snprintf(cell, sizeof cell, "%-14s", "controller");
  out << cell;
  for (const auto& [name, v] : scores.front().values) {
    std::snprintf(cell, sizeof cell, " %14s", name.c_str());
    out << cell;
  }
  out << "\n";
  for (const Score& s : scores) {
    std::snprintf(cell, sizeof cell, "%-14s", s.id.c_str());
    out << cell;
    for (const auto& [name, v] : s.values) {
      std::snprintf(cell, sizeof cell, " %14.6g", v);
      out << cell;
    }
    out << "\n";
  }
  for (const Score& s : scores) {
    if (s.driven_by.empty()) continue;
    out << s.id << "'s run was driven by";
    for (const auto& [cycle, controller] : s.driven_by)
      out << " " << controller << " from cycle " << cycle;
    out << ": its figures are not " << s.id << "'s alone\n";
  }
  return out.str();
}

}  // namespace servo::experiment
