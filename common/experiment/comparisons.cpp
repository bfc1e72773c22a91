#include "experiment/comparisons.h"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "control/characteristic_model_prior.h"
#include "experiment/closed_loop_run.h"
#include "experiment/json_file.h"
#include "experiment/open_loop_runs.h"

namespace servo::experiment {

namespace {

struct Timing {
  FesoUpdate update;
  int delay;
};
constexpr Timing kTimings[] = {{FesoUpdate::kPreviousMeasurement, 1},
                               {FesoUpdate::kPreviousMeasurement, 0},
                               {FesoUpdate::kNewestMeasurement, 1},
                               {FesoUpdate::kNewestMeasurement, 0}};

std::string timing_name(FesoUpdate update, int delay) {
  return std::string(update == FesoUpdate::kNewestMeasurement ? "newest" : "previous") + " delay " +
         std::to_string(delay);
}

bool same_timing(const FesoParameters& p, const Timing& t) {
  return p.update == t.update && p.compensation_delay_cycles == t.delay;
}

std::string number(const char* format, double v) {
  char buf[48];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

ExperimentConfig with_observer(const ExperimentConfig& e, const Timing& t, double b0) {
  ExperimentConfig v = e;
  v.observer.update = t.update;
  v.observer.compensation_delay_cycles = t.delay;
  v.observer.b0 = b0;
  return v;
}

const CascadeParameters* find_dsftsc(const ExperimentConfig& e, bool feso) {
  for (const auto& c : e.controllers)
    if (c.law == "dsftsc" && c.feso_compensation == feso) return &c;
  return nullptr;
}

Score closed_loop(const ExperimentConfig& e, const CascadeParameters& c) {
  return score_tracking(e, c.id, run_closed_loop(e, c));
}

void closed_loop_comparisons(const ExperimentConfig& e, Comparisons& out) {
  const CascadeParameters* without = find_dsftsc(e, false);
  const CascadeParameters* with = find_dsftsc(e, true);
  const std::string file_b0 = "b0 " + number("%.3g", e.observer.b0);
  const std::string match_b0 = "b0 " + number("%.3g", matched_b0(e)) + " (matched)";
  if (with) {
    for (const Timing& t : kTimings) {
      const std::string mark = same_timing(e.observer, t) ? " (file)" : "";
      out.rows.push_back({"feso_timing", timing_name(t.update, t.delay) + mark,
                          closed_loop(with_observer(e, t, e.observer.b0), *with)});
    }
  }
  const double ki = comparison_speed_ki(e);
  for (const bool integral : {false, true}) {
    const std::string loop = integral ? "PI ki " + number("%.3g", ki) : "P";
    auto speed_loop = [&](CascadeParameters c) {
      if (integral) c.speed_loop.ki = ki;
      return c;
    };
    if (without)
      out.rows.push_back(
          {"b0_speed_loop", loop + ", no FESO", closed_loop(e, speed_loop(*without))});
    if (!with) continue;
    for (const Timing& t : {kTimings[0], kTimings[3]}) {
      for (const double b0 : {e.observer.b0, matched_b0(e)}) {
        const std::string name = loop + ", " + (b0 == e.observer.b0 ? file_b0 : match_b0) + ", " +
                                 timing_name(t.update, t.delay);
        out.rows.push_back(
            {"b0_speed_loop", name, closed_loop(with_observer(e, t, b0), speed_loop(*with))});
      }
    }
  }
  for (const double period : {0.005, 0.01, 0.02, 0.04}) {
    for (const CascadeParameters* c : {without, with}) {
      if (!c) continue;
      for (const double varpi : {c->model.interval.varpi, 100.0}) {
        bool clipped = false;
        const CascadeParameters at = at_position_period(*c, period, e.base_period, varpi, &clipped);
        Score s = closed_loop(e, at);
        s.values.push_back({"prior_clip", clipped ? 1.0 : 0.0});
        out.rows.push_back({"position_period",
                            number("%g ms", period * 1e3) + ", varpi " + number("%g", varpi), s});
      }
    }
  }
}

void modeling_comparisons(const ExperimentConfig& e, Comparisons& out) {
  auto run = [](const ExperimentConfig& v, bool compensate) {
    return score_modeling(v, compensate ? "cm_feso" : "cm", run_modeling(v, compensate));
  };
  for (const Timing& t : kTimings) {
    const std::string mark = same_timing(e.observer, t) ? " (file)" : "";
    out.rows.push_back({"feso_timing", timing_name(t.update, t.delay) + mark,
                        run(with_observer(e, t, e.observer.b0), true)});
  }
  const double ki = comparison_speed_ki(e);
  for (const bool integral : {false, true}) {
    ExperimentConfig v = e;
    if (integral) v.modeling.speed_loop.ki = ki;
    const std::string loop = integral ? "PI ki " + number("%.3g", ki) : "P";
    out.rows.push_back({"b0_speed_loop", loop + ", no FESO", run(v, false)});
    for (const Timing& t : {kTimings[0], kTimings[3]}) {
      for (const double b0 : {e.observer.b0, matched_b0(e)}) {
        const std::string name = loop + ", b0 " + number("%.3g", b0) +
                                 (b0 == e.observer.b0 ? "" : " (matched)") + ", " +
                                 timing_name(t.update, t.delay);
        out.rows.push_back({"b0_speed_loop", name, run(with_observer(v, t, b0), true)});
      }
    }
  }
}

}  // namespace

double matched_b0(const ExperimentConfig& e) { return e.nominal.b(); }

double comparison_speed_ki(const ExperimentConfig& e) {
  for (const auto& c : e.controllers)
    if (c.law == "proportional" && c.speed_loop.ki > 0.0) return c.speed_loop.ki;
  return 1.6;
}

CascadeParameters at_position_period(const CascadeParameters& c, double period, double base_period,
                                     double varpi, bool* prior_clipped) {
  CascadeParameters out = c;
  const double cycles = std::round(period / base_period);
  if (cycles < 1 || std::fabs(period / base_period - cycles) > 1e-6)
    throw std::invalid_argument("position period must be a whole number of base periods");
  out.position_period_cycles = static_cast<int>(cycles);
  const double dt = cycles * base_period;
  out.model.interval.varpi = varpi;
  out.model.box = out.model.interval.box(dt);
  const SpeedLoopPlant plant = proportional_speed_loop_plant(c.nominal, c.speed_loop.kp, c.units);
  const Eigen::Vector3d prior = characteristic_model_prior(plant, dt);
  out.model.initial = prior.cwiseMax(out.model.box.lower).cwiseMin(out.model.box.upper);
  if (prior_clipped) *prior_clipped = out.model.initial != prior;
  return out;
}

Comparisons run_comparisons(const ExperimentConfig& e) {
  Comparisons out;
  out.experiment = e.name;
  if (e.kind == ExperimentConfig::Kind::kClosedLoop) closed_loop_comparisons(e, out);
  if (e.kind == ExperimentConfig::Kind::kModeling) modeling_comparisons(e, out);
  return out;
}

std::string format_comparisons(const Comparisons& c) {
  std::ostringstream out;
  std::string group;
  char cell[96];
  for (const ComparisonRow& row : c.rows) {
    if (row.group != group) {
      group = row.group;
      out << "\n" << c.experiment << ", comparison " << group << ":\n";
      std::snprintf(cell, sizeof cell, "%-50s %-12s", "variant", "controller");
      out << cell;
      for (const auto& [name, v] : row.score.values) {
        if (name.size() > 4 && name.compare(name.size() - 4, 4, "_rad") == 0) continue;
        std::snprintf(cell, sizeof cell, " %12.12s", name.c_str());
        out << cell;
      }
      out << "\n";
    }
    std::snprintf(cell, sizeof cell, "%-50s %-12s", row.variant.c_str(), row.score.id.c_str());
    out << cell;
    for (const auto& [name, v] : row.score.values) {
      if (name.size() > 4 && name.compare(name.size() - 4, 4, "_rad") == 0) continue;
      std::snprintf(cell, sizeof cell, " %12.5g", v);
      out << cell;
    }
    out << "\n";
  }
  return out.str();
}

void write_comparisons_json(const std::string& path, const Comparisons& c) {
  nlohmann::ordered_json doc;
  doc["experiment"] = c.experiment;
  doc["comparisons"] = nlohmann::ordered_json::array();
  for (const ComparisonRow& row : c.rows) {
    nlohmann::ordered_json entry = {
        {"group", row.group}, {"variant", row.variant}, {"controller", row.score.id}};
    for (const auto& [name, v] : row.score.values) entry[name] = json_figure(v);
    doc["comparisons"].push_back(std::move(entry));
  }
  write_json_file(path, doc);
}

}  // namespace servo::experiment
