// servo-experiment: runs every controller of an experiment file in one
// process and writes DIR/metrics.json and DIR/<id>.csv; --trace records each closed-loop run to
// MCAP, --plots draws the traces with servo-plot's library.
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "bridge/experiment_trace.h"
#include "config/config_node.h"
#include "experiment/closed_loop_run.h"
#include "experiment/comparisons.h"
#include "experiment/experiment_config.h"
#include "experiment/open_loop_runs.h"
#include "experiment/scores.h"
#include "plot/trace_plots.h"
#include "runtime/logging.h"

namespace {

constexpr const char* kUsage =
    "usage: servo-experiment --config config/experiments/NAME.yaml --out DIR\n"
    "                        [--controllers id,id,...] [--position-period SECONDS]\n"
    "                        [--speed-ki A_PER_RAD] [--trace FILE.mcap [--plots DIR]]\n"
    "                        [--compare] [--quiet]\n"
    "Runs every controller listed in the experiment file in one process and writes\n"
    "DIR/metrics.json and DIR/<controller>.csv (SI units), then prints a table.\n"
    "--position-period and --speed-ki override every controller of the file.\n"
    "--trace FILE.mcap records every cycle of each closed-loop run (the servo topics, in\n"
    "simulated time from 0) to one MCAP file a controller: FILE_<controller>.mcap.\n"
    "--plots DIR then writes servo-plot's PNGs of each trace to DIR.\n"
    "--compare also runs the clean comparisons (FESO timing, b0 paper/matched, P/PI speed\n"
    "loop, position periods with their own box), prints them and writes DIR/comparisons.json.\n";

struct Options {
  std::string config, out, trace, plots;
  std::vector<std::string> only;
  double position_period = 0.0;
  double speed_ki = -1.0;
  bool quiet = false;
  bool compare = false;
};

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  size_t start = 0;
  while (start <= s.size()) {
    const size_t comma = s.find(',', start);
    const std::string part = s.substr(start, comma == std::string::npos ? comma : comma - start);
    if (!part.empty()) out.push_back(part);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

bool parse(int argc, char** argv, Options& o) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](const char* name) -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument(std::string(name) + " needs a value");
      return argv[++i];
    };
    if (a == "--help" || a == "-h") {
      std::fputs(kUsage, stdout);
      std::exit(0);
    } else if (a == "--config") {
      o.config = value("--config");
    } else if (a == "--out") {
      o.out = value("--out");
    } else if (a == "--controllers") {
      o.only = split(value("--controllers"));
    } else if (a == "--position-period") {
      o.position_period = std::stod(value("--position-period"));
    } else if (a == "--speed-ki") {
      o.speed_ki = std::stod(value("--speed-ki"));
    } else if (a == "--trace") {
      o.trace = value("--trace");
    } else if (a == "--plots") {
      o.plots = value("--plots");
    } else if (a == "--compare") {
      o.compare = true;
    } else if (a == "--quiet") {
      o.quiet = true;
    } else {
      throw std::invalid_argument("unknown option " + a);
    }
  }
  if (!o.plots.empty() && o.trace.empty()) throw std::invalid_argument("--plots needs --trace");
  return !o.config.empty() && !o.out.empty();
}

// run_closed_loop, recording every cycle to `path`.
servo::experiment::Trace run_traced(const servo::experiment::ExperimentConfig& e,
                                    const servo::CascadeParameters& c, const std::string& path) {
  servo::bridge::ControllerRunTrace recording(path, e, c);
  servo::experiment::ClosedLoopRun run(e, c);
  servo::experiment::Trace trace;
  trace.reserve(static_cast<size_t>(e.cycles()));
  while (!run.done()) {
    trace.push_back(run.step());
    recording.record(run.last_cycle(), run.limiter().counters());
  }
  if (!recording.close()) throw std::runtime_error(recording.error());
  if (recording.counters().droppedTotal() > 0) {
    spdlog::warn("{}: {} samples dropped", path, recording.counters().droppedTotal());
  }
  return trace;
}

}  // namespace

int main(int argc, char** argv) {
  servo::runtime::configure_logging("servo-experiment");
  using namespace servo::experiment;
  Options opt;
  try {
    if (!parse(argc, argv, opt)) {
      std::fputs(kUsage, stderr);
      return 2;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "servo-experiment: %s\n%s", e.what(), kUsage);
    return 2;
  }
  try {
    ExperimentConfig e = load_experiment(opt.config);
    std::filesystem::create_directories(opt.out);
    std::vector<Score> scores;
    std::vector<std::string> traces;
    if (!opt.trace.empty() && e.kind != ExperimentConfig::Kind::kClosedLoop) {
      spdlog::warn("--trace records closed-loop experiments only: nothing traced");
    }
    if (e.kind == ExperimentConfig::Kind::kClosedLoop) {
      for (servo::CascadeParameters c : e.controllers) {
        if (!opt.only.empty() &&
            std::find(opt.only.begin(), opt.only.end(), c.id) == opt.only.end())
          continue;
        if (opt.position_period > 0.0 && c.law == servo::PositionLaw::kDsftsc) {
          c.position_period_cycles =
              std::max(1, static_cast<int>(std::lround(opt.position_period / e.base_period)));
        }
        if (opt.speed_ki >= 0.0) c.speed_loop.ki = opt.speed_ki;
        Trace trace;
        if (opt.trace.empty()) {
          trace = run_closed_loop(e, c);
        } else {
          traces.push_back(servo::bridge::controller_trace_path(opt.trace, c.id));
          trace = run_traced(e, c, traces.back());
        }
        write_csv(opt.out + "/" + c.id + ".csv", trace);
        scores.push_back(score_tracking(e, c.id, trace));
      }
    } else if (e.kind == ExperimentConfig::Kind::kModeling) {
      for (const bool compensate : {false, true}) {
        const std::string id = compensate ? "cm_feso" : "cm";
        const Trace trace = run_modeling(e, compensate);
        write_csv(opt.out + "/" + id + ".csv", trace);
        scores.push_back(score_modeling(e, id, trace));
      }
    } else {
      const Trace trace = run_open_loop_current(e);
      write_csv(opt.out + "/open_loop.csv", trace);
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
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
  return 0;
}
