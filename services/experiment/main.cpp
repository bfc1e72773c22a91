// servo-experiment: runs every controller of an experiment file in one
// process and writes DIR/metrics.json and DIR/<id>.csv (no CSV with --no-csv); --trace records
// each closed-loop run to MCAP, --plots draws the traces with servo-plot's library; --sweep runs a
// grid of the file's keys on a thread pool and writes DIR/sweep.csv and one heat map a controller.
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "config/config_node.h"
#include "experiment/closed_loop_run.h"
#include "experiment/comparisons.h"
#include "experiment/experiment_config.h"
#include "experiment/open_loop_runs.h"
#include "experiment/scores.h"
#include "plot/trace_plots.h"
#include "runtime/logging.h"
#include "runtime/parallel_tasks.h"
#include "runtime/progress_line.h"
#include "service/command_line.h"
#include "service/controller_ids.h"
#include "sweep.h"
#include "wire/experiment_trace.h"

namespace {

struct Options {
  std::string config, out, trace, plots;
  std::vector<std::string> only;
  double position_period = 0.0;  // 0: each controller's own
  std::optional<double> speed_ki;
  bool quiet = false;
  bool compare = false;
  bool no_csv = false;
  std::vector<std::string> sweeps;
  unsigned jobs = std::max(1u, std::thread::hardware_concurrency());
  std::string map_metric;
};

// Exits 0 on --help and 2 on a bad command line (service/command_line.h).
Options parse(int argc, char** argv) {
  Options o;
  CLI::App app{
      "Runs every controller listed in the experiment file in one process and writes\n"
      "DIR/metrics.json and DIR/<controller>.csv (SI units), then prints a table.",
      "servo-experiment"};
  app.add_option("--config", o.config, "the experiment file (config/experiments/NAME.yaml)")
      ->type_name("FILE")
      ->required();
  app.add_option("--out", o.out, "the result directory")->type_name("DIR")->required();
  servo::service::add_controllers_option(app, o.only, "only these controllers of the file");
  app.add_option("--position-period", o.position_period,
                 "the position-loop period of every DSFTSC controller of the file")
      ->type_name("SECONDS")
      ->check(servo::service::kPositiveNumber);
  app.add_option("--speed-ki", o.speed_ki, "the speed-loop ki of every controller of the file")
      ->type_name("A_PER_RAD")
      ->check(servo::service::kNonNegativeNumber);
  CLI::Option* trace =
      app.add_option("--trace", o.trace,
                     "records every cycle of each closed-loop run (the servo topics, in "
                     "simulated time from 0) to one MCAP file a controller: FILE_<controller>.mcap")
          ->type_name("FILE.mcap");
  app.add_option("--plots", o.plots, "writes servo-plot's PNGs of each trace to DIR")
      ->type_name("DIR")
      ->needs(trace);
  app.add_flag("--compare", o.compare,
               "also runs the clean comparisons (FESO timing, b0 paper/matched, P/PI speed loop, "
               "position periods with their own box), prints them and writes DIR/comparisons.json");
  app.add_option("--sweep", o.sweeps,
                 "runs the grid of these keys of the experiment file (repeat for more axes; "
                 "e.g. rig_factors.load_inertia=0.8,1,1.25) and writes DIR/sweep.csv and "
                 "DIR/sweep_<controller>.png")
      ->type_name("KEY=V1,V2,...")
      ->excludes(trace)
      ->excludes("--compare");
  app.add_flag("--no-csv", o.no_csv,
               "writes no DIR/<controller>.csv, only metrics.json (the runs and the scores are "
               "the same; bench/experiment/experiment_speed.py times the CSV's cost with it)")
      ->excludes("--sweep");
  app.add_option("--jobs", o.jobs,
                 "sweep cells, or a closed-loop experiment's controllers, run at once (default: "
                 "the machine's cores; 1: one after the other, with a progress line for each)")
      ->type_name("N")
      ->check(CLI::PositiveNumber);
  app.add_option("--map-metric", o.map_metric,
                 "the figure the sweep's heat maps show (default rmse_deg; a step: dmae_deg)")
      ->type_name("NAME")
      ->check(CLI::IsMember({"rmse_deg", "mae_deg", "settling_time_s", "smae_deg", "dmae_deg"}));
  app.add_flag("--quiet", o.quiet,
               "prints no table and no progress line (shown on stderr only when it is a terminal)");
  servo::service::parse_or_exit(app, argc, argv);
  servo::service::drop_empty_items(app, "--controllers", o.only, false);
  return o;
}

// The running RMSE (deg) of the scored window, for the progress line.
class RunningRmse {
 public:
  explicit RunningRmse(double from_s) : from_s_(from_s) {}
  void add(const servo::experiment::TraceRow& row) {
    if (row.t < from_s_) return;
    const double error = row.load_position - row.reference;
    sum_ += error * error;
    ++n_;
  }
  double degrees() const { return n_ > 0 ? std::sqrt(sum_ / n_) * 180.0 / M_PI : -1.0; }

 private:
  double from_s_, sum_ = 0.0;
  long n_ = 0;
};

// run_closed_loop, with the progress line.
servo::experiment::Trace run_shown(const servo::experiment::ExperimentConfig& e,
                                   const servo::CascadeParameters& c,
                                   servo::runtime::ProgressLine& progress) {
  servo::experiment::ClosedLoopRun run(e, c);
  servo::experiment::Trace trace;
  trace.reserve(static_cast<size_t>(e.cycles()));
  RunningRmse rmse(e.metrics_from);
  const std::string label = e.name + "  " + c.id;
  while (!run.done()) {
    trace.push_back(run.step());
    rmse.add(trace.back());
    if (progress.due())
      progress.update(label, "cycle", static_cast<long>(trace.size()), e.cycles(), rmse.degrees());
  }
  progress.finish();
  return trace;
}

// run_closed_loop, recording every cycle to `path`.
servo::experiment::Trace run_traced(const servo::experiment::ExperimentConfig& e,
                                    const servo::CascadeParameters& c, const std::string& path) {
  servo::wire::ControllerRunTrace recording(path, e, c);
  servo::experiment::ClosedLoopRun run(e, c);
  servo::experiment::Trace trace;
  trace.reserve(static_cast<size_t>(e.cycles()));
  while (!run.done()) {
    trace.push_back(run.step());
    recording.record(run.last_cycle(), run.limiter().counters());
  }
  if (!recording.close()) throw std::runtime_error(recording.error());
  if (recording.counters().dropped_total() > 0) {
    spdlog::warn("{}: {} samples dropped", path, recording.counters().dropped_total());
  }
  return trace;
}

// The controllers of `e` that --controllers asks for (all when it is not given); an id the file
// does not have is refused.
std::vector<servo::CascadeParameters> chosen_controllers(
    const servo::experiment::ExperimentConfig& e, const std::vector<std::string>& only) {
  std::vector<std::string> ids;
  for (const servo::CascadeParameters& c : e.controllers) ids.push_back(c.id);
  servo::service::require_known_ids("--controllers", only, ids, e.file);
  std::vector<servo::CascadeParameters> chosen;
  for (const servo::CascadeParameters& c : e.controllers)
    if (only.empty() || std::find(only.begin(), only.end(), c.id) != only.end())
      chosen.push_back(c);
  return chosen;
}

// --position-period as whole cycles of the experiment's base period; anything else is refused.
int position_period_cycles(double seconds, double base_period) {
  const double cycles = seconds / base_period;
  const double whole = std::round(cycles);
  if (whole < 1.0 || std::fabs(cycles - whole) > 1e-9 * whole)
    throw std::invalid_argument(fmt::format(
        "--position-period {}: not a whole number of the experiment's {} s cycles ({:.4g} cycles)",
        seconds, base_period, cycles));
  return static_cast<int>(whole);
}

}  // namespace

int main(int argc, char** argv) {
  servo::runtime::configure_logging("servo-experiment");
  using namespace servo::experiment;
  const Options opt = parse(argc, argv);
  try {
    if (!opt.sweeps.empty()) {
      std::vector<SweepAxis> axes;
      for (const std::string& s : opt.sweeps) axes.push_back(parse_sweep_axis(s));
      servo::runtime::ProgressLine progress(opt.quiet);
      const std::string label = "sweep " + std::filesystem::path(opt.config).stem().string();
      const SweepResult r =
          run_sweep(opt.config, axes, opt.only, opt.jobs, [&](std::size_t done, std::size_t total) {
            progress.update(label, "runs", static_cast<long>(done), static_cast<long>(total), -1.0);
          });
      progress.finish();
      std::filesystem::create_directories(opt.out);
      const std::string csv = sweep_csv(r);
      std::ofstream file(opt.out + "/sweep.csv");
      file << csv;
      file.close();
      if (!file) throw std::runtime_error("cannot write " + opt.out + "/sweep.csv");
      if (!opt.quiet) std::fputs(csv.c_str(), stdout);
      const std::string metric =
          !opt.map_metric.empty() ? opt.map_metric : (r.step_scored ? "dmae_deg" : "rmse_deg");
      const std::string title = std::filesystem::path(opt.config).stem().string();
      for (const std::string& png : plot_sweep_maps(r, metric, title, opt.out))
        spdlog::info("map {}", png);
      return 0;
    }
    ExperimentConfig e = load_experiment(opt.config);
    std::filesystem::create_directories(opt.out);
    std::vector<Score> scores;
    std::vector<std::string> traces;
    servo::runtime::ProgressLine progress(opt.quiet);
    if (!opt.trace.empty() && e.kind != ExperimentConfig::Kind::kClosedLoop) {
      spdlog::warn("--trace records closed-loop experiments only: nothing traced");
    }
    if (e.kind == ExperimentConfig::Kind::kClosedLoop) {
      const int position_cycles = opt.position_period > 0.0
                                      ? position_period_cycles(opt.position_period, e.base_period)
                                      : 0;
      std::vector<servo::CascadeParameters> chosen = chosen_controllers(e, opt.only);
      for (servo::CascadeParameters& c : chosen) {
        if (position_cycles > 0 && c.law == "dsftsc") c.position_period_cycles = position_cycles;
        if (opt.speed_ki) c.speed_loop.ki = *opt.speed_ki;
      }
      // Each controller's run is independent and deterministic and writes only its own CSV and
      // score: on --jobs threads the results are the same bytes as one after the other. A
      // recorded run (--trace) or a single job runs in turn, with the per-cycle progress line.
      scores.resize(chosen.size());
      const bool in_turn = !opt.trace.empty() || opt.jobs <= 1 || chosen.size() <= 1;
      const std::string label = e.name + "  controllers";
      servo::runtime::run_parallel_tasks(
          chosen.size(), in_turn ? 1u : opt.jobs,
          [&](std::size_t i) {
            const servo::CascadeParameters& c = chosen[i];
            Trace trace;
            if (!in_turn) {
              trace = run_closed_loop(e, c);
            } else if (opt.trace.empty()) {
              trace = run_shown(e, c, progress);
            } else {
              traces.push_back(servo::wire::controller_trace_path(opt.trace, c.id));
              trace = run_traced(e, c, traces.back());
            }
            if (!opt.no_csv) write_csv(opt.out + "/" + c.id + ".csv", trace);
            scores[i] = score_tracking(e, c.id, trace);
          },
          in_turn ? std::function<void(std::size_t, std::size_t)>{}
                  : [&](std::size_t done, std::size_t total) {
                      progress.update(label, "runs", static_cast<long>(done),
                                      static_cast<long>(total), -1.0);
                    });
      if (!in_turn) progress.finish();
    } else if (e.kind == ExperimentConfig::Kind::kModeling) {
      for (const bool compensate : {false, true}) {
        const std::string id = compensate ? "cm_feso" : "cm";
        const Trace trace = run_modeling(e, compensate);
        if (!opt.no_csv) write_csv(opt.out + "/" + id + ".csv", trace);
        scores.push_back(score_modeling(e, id, trace));
      }
    } else {
      const Trace trace = run_open_loop_current(e);
      if (!opt.no_csv) write_csv(opt.out + "/open_loop.csv", trace);
    }
    write_metrics_json(opt.out + "/metrics.json", e.name, scores);
    if (!opt.quiet) std::fputs(format_table(e.name, scores).c_str(), stdout);
    if (opt.compare) {
      const Comparisons comparisons = run_comparisons(e);
      write_comparisons_json(opt.out + "/comparisons.json", comparisons);
      if (!opt.quiet) std::fputs(format_comparisons(comparisons).c_str(), stdout);
    }
    for (const std::string& path : traces) {
      spdlog::info("trace {}", path);
      if (opt.plots.empty()) continue;
      servo::plot::PlotOptions plots;
      plots.out_dir = opt.plots;
      for (const std::string& png : servo::plot::plot_trace(path, plots)) {
        spdlog::info("plot {}", png);
      }
    }
  } catch (const servo::config::ConfigError& e) {
    spdlog::error("refused configuration: {}", e.what());
    return 2;
  } catch (const std::invalid_argument& e) {
    spdlog::error("refused: {}", e.what());
    return 2;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
  return 0;
}
