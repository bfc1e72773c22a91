#include "sweep.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "experiment/closed_loop_run.h"
#include "plot/gnuplot.h"
#include "runtime/parallel_tasks.h"
#include "service/controller_ids.h"

namespace servo::experiment {

SweepAxis parse_sweep_axis(const std::string& text) {
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw std::invalid_argument("--sweep '" + text + "': expected KEY=V1,V2,...");
  SweepAxis axis;
  axis.key = text.substr(0, eq);
  std::stringstream values(text.substr(eq + 1));
  std::string v;
  while (std::getline(values, v, ',')) {
    if (v.empty()) throw std::invalid_argument("--sweep '" + text + "': an empty value");
    axis.values.push_back(v);
  }
  if (axis.values.empty()) throw std::invalid_argument("--sweep '" + text + "': no values");
  return axis;
}

std::vector<std::vector<Setting>> sweep_grid(const std::vector<SweepAxis>& axes) {
  std::vector<std::vector<Setting>> grid{{}};
  for (const SweepAxis& axis : axes) {
    std::vector<std::vector<Setting>> next;
    for (const auto& cell : grid) {
      for (const std::string& v : axis.values) {
        next.push_back(cell);
        next.back().push_back({axis.key, v});
      }
    }
    grid = std::move(next);
  }
  return grid;
}

SweepResult run_sweep(const std::string& experiment_file, const std::vector<SweepAxis>& axes,
                      const std::vector<std::string>& only, unsigned jobs,
                      const std::function<void(std::size_t, std::size_t)>& on_progress) {
  SweepResult result;
  result.axes = axes;
  const std::vector<std::vector<Setting>> grid = sweep_grid(axes);
  std::vector<ExperimentConfig> cells;
  cells.reserve(grid.size());
  for (const auto& settings : grid) {
    cells.push_back(load_experiment(experiment_file, settings));
    if (cells.back().kind != ExperimentConfig::Kind::kClosedLoop)
      throw std::invalid_argument(experiment_file + ": --sweep runs closed-loop experiments only");
  }
  std::vector<std::string> ids;
  for (const CascadeParameters& law : cells.front().controllers) ids.push_back(law.id);
  servo::service::require_known_ids("--controllers", only, ids, experiment_file);
  result.step_scored = cells.front().step.enabled;
  for (std::size_t c = 0; c < cells.size(); ++c) {
    for (const CascadeParameters& law : cells[c].controllers) {
      if (!only.empty() && std::find(only.begin(), only.end(), law.id) == only.end()) continue;
      SweepRow row;
      row.cell = c;
      for (const Setting& s : grid[c]) row.values.push_back(s.value);
      row.controller = law.id;
      result.rows.push_back(row);
    }
  }

  // Each row is written by its own task only.
  runtime::run_parallel_tasks(
      result.rows.size(), jobs,
      [&](std::size_t i) {
        SweepRow& row = result.rows[i];
        const ExperimentConfig& e = cells[row.cell];
        for (const CascadeParameters& law : e.controllers) {
          if (law.id != row.controller) continue;
          row.score = score_tracking(e, law.id, run_closed_loop(e, law));
          row.fault = row.score.get("fault_time_s") >= 0.0;
        }
      },
      on_progress);
  return result;
}

namespace {
std::string number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", x);
  return buf;
}

// Three digits on the map; the CSV keeps nine.
std::string label(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", x);
  return buf;
}

std::vector<std::string> metric_names(const SweepResult& r) {
  std::vector<std::string> names{"rmse_deg", "mae_deg"};
  if (r.step_scored) {
    for (const char* n : {"settling_time_s", "smae_deg", "dmae_deg"}) names.push_back(n);
  }
  return names;
}
}  // namespace

std::string sweep_csv(const SweepResult& r) {
  std::string out;
  for (const SweepAxis& a : r.axes) out += a.key + ",";
  out += "controller,rmse_deg,max_abs_error_deg,fault";
  if (r.step_scored) out += ",settling_time_s,smae_deg,dmae_deg";
  out += "\n";
  for (const SweepRow& row : r.rows) {
    for (const std::string& v : row.values) out += v + ",";
    out += row.controller;
    const std::vector<std::string> names = metric_names(r);
    for (std::size_t i = 0; i < names.size(); ++i) {
      out += "," + number(row.score.get(names[i]));
      if (i == 1) out += row.fault ? ",1" : ",0";
    }
    out += "\n";
  }
  return out;
}

std::vector<std::string> plot_sweep_maps(const SweepResult& r, const std::string& metric,
                                         const std::string& title, const std::string& dir) {
  namespace fs = std::filesystem;
  std::vector<std::string> pngs;
  // The map's axes are the axes with more than one value; a single-valued
  // one (a fixed setting) only names the cells.
  std::vector<std::size_t> varying;
  for (std::size_t a = 0; a < r.axes.size(); ++a)
    if (r.axes[a].values.size() > 1) varying.push_back(a);
  if (varying.empty() || varying.size() > 2) return pngs;
  fs::create_directories(dir);
  const SweepAxis& x = r.axes[varying[0]];
  const bool two = varying.size() == 2;
  // The index of a cell along axis a (the first axis slowest).
  auto index_along = [&](std::size_t cell, std::size_t a) {
    std::size_t stride = 1;
    for (std::size_t b = a + 1; b < r.axes.size(); ++b) stride *= r.axes[b].values.size();
    return (cell / stride) % r.axes[a].values.size();
  };
  std::vector<std::string> controllers;
  for (const SweepRow& row : r.rows)
    if (std::find(controllers.begin(), controllers.end(), row.controller) == controllers.end())
      controllers.push_back(row.controller);
  for (const std::string& id : controllers) {
    const std::string stem = (fs::path(dir) / ("sweep_" + id)).string();
    std::ofstream data(stem + ".dat");
    // The colour scale is logarithmic: a fault, a non-finite or a
    // non-positive figure gets no colour, only its label.
    bool coloured = false;
    for (const SweepRow& row : r.rows) {
      if (row.controller != id) continue;
      const std::size_t i = index_along(row.cell, varying[0]);
      const std::size_t j = two ? index_along(row.cell, varying[1]) : 0;
      const double v = row.score.get(metric);
      const bool colour = !row.fault && std::isfinite(v) && v > 0.0;
      coloured = coloured || colour;
      data << i << " " << j << " " << (colour ? number(v) : "NaN") << " "
           << (row.fault ? std::string("FAULT") : label(v)) << "\n";
    }
    data.close();
    std::ofstream script(stem + ".gp");
    script << "if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {\n"
           << "  set terminal pngcairo noenhanced size 720,560 font 'sans,10'\n"
           << "} else {\n  set terminal png noenhanced size 720,560\n}\n"
           << "set output '" << stem << ".png'\n"
           << "set title '" << title << ": " << id << ", " << metric << "'\n"
           << "set xlabel '" << x.key << "'\n"
           << "set ylabel '" << (two ? r.axes[varying[1]].key : "") << "'\n"
           << "set palette rgbformulae 33,13,10\nunset key\n"
           << (coloured ? "set logscale cb\nset cblabel '" + metric + " (log)'\n"
                        : std::string("set cbrange [0:1]\n"));
    script << "set xtics (";
    for (std::size_t i = 0; i < x.values.size(); ++i)
      script << (i ? ", " : "") << "'" << x.values[i] << "' " << i;
    script << ")\nset ytics (";
    const std::vector<std::string> ys =
        two ? r.axes[varying[1]].values : std::vector<std::string>{""};
    for (std::size_t j = 0; j < ys.size(); ++j)
      script << (j ? ", " : "") << "'" << ys[j] << "' " << j;
    script << ")\nset xrange [-0.5:" << x.values.size() - 0.5
           << "]\nset yrange [-0.5:" << ys.size() - 0.5 << "]\n"
           << "plot '" << stem << ".dat' using 1:2:3 with image, '' using 1:2:4 with labels\n";
    script.close();
    const plot::GnuplotRun run =
        plot::run_gnuplot("gnuplot", stem + ".gp", stem + ".log", std::chrono::seconds(30));
    if (!run.ok) throw std::runtime_error(run.error);
    for (const char* ext : {".log", ".gp", ".dat"}) fs::remove(stem + ext);
    pngs.push_back(stem + ".png");
  }
  return pngs;
}

}  // namespace servo::experiment
