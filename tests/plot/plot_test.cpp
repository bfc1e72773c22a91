// servo-plot on small generated traces: decoding, the six PNGs, the command line.
#include <gtest/gtest.h>
#include <stdlib.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <regex>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "control/units.h"
#include "experiment/closed_loop_run.h"
#include "experiment/experiment_config.h"
#include "experiment/scores.h"
#include "plot/trace_data.h"
#include "plot/trace_plots.h"
#include "wire/control_conversions.h"
#include "wire/experiment_trace.h"
#include "wire/trace_session.h"
#include "wire_test_support.h"

namespace servo::plot {
namespace {

using wire::testing::TempDir;

experiment::ExperimentConfig sine_experiment(double duration) {
  experiment::ExperimentConfig e =
      experiment::load_experiment(std::string(SERVO_CONFIG_DIR) + "/experiments/sine.yaml");
  e.duration = duration;
  return e;
}

const CascadeParameters& controller_of(const experiment::ExperimentConfig& e,
                                       const std::string& id) {
  for (const CascadeParameters& candidate : e.controllers) {
    if (candidate.id == id) return candidate;
  }
  throw std::invalid_argument("no controller " + id + " in " + e.file);
}

// The first `duration` s of the sine experiment with one controller, recorded as
// servo-experiment does; `scores`, when given, gets what servo-experiment's metrics.json would
// say of the run.
std::string sine_trace(const TempDir& dir, const std::string& controller = "dsftsc_feso",
                       double duration = 0.3, experiment::Score* scores = nullptr) {
  const experiment::ExperimentConfig e = sine_experiment(duration);
  const CascadeParameters& c = controller_of(e, controller);
  const std::string path = wire::controller_trace_path(dir.file("sine.mcap"), c.id);
  wire::ControllerRunTrace recording(path, e, c);
  experiment::ClosedLoopRun run(e, c);
  experiment::Trace rows;
  while (!run.done()) {
    rows.push_back(run.step());
    recording.record(run.last_cycle(), run.limiter().counters());
  }
  EXPECT_TRUE(recording.close()) << recording.error();
  if (scores != nullptr) *scores = experiment::score_tracking(e, c.id, rows);
  return path;
}

// A trace as servo-recorder writes one of a servo-launch run of `driver` on a system of four
// controllers: every controller's output channel (the idle ones computing too; an idle pid
// saturated at +13 A), servo.run without a "controller" key, and a supervisor ARMED for the
// first 50 cycles, then RUNNING with `driver` active (`fallback` from cycle 150 when given, as a
// watchdog would switch); `silent_supervisor`: no status in cycles 150 to 249.
std::string launch_trace(const TempDir& dir, const std::string& driver = "dsc",
                         bool with_status = true, const std::string& fallback = {},
                         bool silent_supervisor = false) {
  const experiment::ExperimentConfig e = sine_experiment(0.3);
  const std::vector<std::string> ids = {"dsc", "dsftsc", "dsftsc_feso", "pid"};
  trace::TraceRecorderOptions options;
  options.output_stem = dir.file("run_" + driver);
  options.threading = trace::WriterThreading::kCallerDriven;
  trace::TraceRecorder recorder(options);
  wire::TraceSession session(recorder, ids);
  wire::RunMetadata metadata = wire::run_metadata(e);
  metadata.run["recorder"] = "servo-recorder";
  session.add_run_metadata(metadata);
  EXPECT_TRUE(recorder.start()) << recorder.error();
  experiment::ClosedLoopRun run(e, controller_of(e, driver));
  while (!run.done()) {
    run.step();
    const experiment::CycleSamples& cycle = run.last_cycle();
    const std::uint64_t k = cycle.rig.cycle;
    const double t = cycle.rig.time;
    const std::uint64_t log_time = wire::to_nanoseconds(t);
    const bool armed = k < 50;
    session.record(wire::to_idl(cycle.rig), log_time);
    session.record(wire::to_idl(k, t, cycle.estimate, cycle.compensation_current), log_time);
    session.record(wire::to_idl(k, t, cycle.reference), log_time);
    for (const std::string& id : ids) {
      ControlOutputs outputs = cycle.controller;
      if (id == "pid" && id != driver) outputs.current_command = 13.0;
      session.record(wire::to_idl(k, t, id, outputs), log_time);
    }
    session.record(wire::to_idl(k, t, armed ? 0.0 : cycle.drive_current, !armed), log_time);
    if (with_status && !(silent_supervisor && k >= 150 && k < 250)) {
      const std::string& active = !fallback.empty() && k >= 150 ? fallback : driver;
      session.record(wire::to_idl(k, t, armed ? servo::SUPERVISOR_ARMED : servo::SUPERVISOR_RUNNING,
                                  active, run.limiter().counters()),
                     log_time);
    }
    recorder.pump();
  }
  EXPECT_TRUE(recorder.close()) << recorder.error();
  return recorder.files().front();
}

std::string text_of(const std::string& path) {
  std::ifstream file(path);
  EXPECT_TRUE(file) << path;
  return std::string((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
}

// The part of a kept plots.gp that draws `png_name`: from its "set output" to the next.
std::string figure_script(const std::string& script, const std::string& png_name) {
  const std::regex start("set output '[^']*/" + png_name + "'\n");
  std::smatch found;
  if (!std::regex_search(script, found, start)) return {};
  const std::size_t begin = static_cast<std::size_t>(found.position(0));
  const std::size_t end = script.find("set output\n", begin);
  return script.substr(begin, end == std::string::npos ? std::string::npos : end - begin);
}

// The figure's "set title" (or multiplot title) text, quotes undone.
std::string title_of(const std::string& figure) {
  std::smatch found;
  const std::regex title("(?:set title|multiplot layout 2,1 title) '((?:[^']|'')*)'");
  if (!std::regex_search(figure, found, title)) return {};
  return std::regex_replace(found[1].str(), std::regex("''"), "'");
}

// The titles of the series in the figure's plot command, in drawing order.
std::vector<std::string> series_titles(const std::string& figure) {
  std::vector<std::string> titles;
  const std::regex title(" title '((?:[^']|'')*)'");
  const std::size_t plot = figure.find("\nplot ");
  if (plot == std::string::npos) return titles;
  const std::string command = figure.substr(plot);
  for (auto it = std::sregex_iterator(command.begin(), command.end(), title);
       it != std::sregex_iterator(); ++it) {
    titles.push_back((*it)[1].str());
  }
  return titles;
}

bool has_series(const std::string& figure, const std::string& title) {
  const std::vector<std::string> titles = series_titles(figure);
  return std::find(titles.begin(), titles.end(), title) != titles.end();
}

// The shaded x intervals of a figure ("set object N rect from X1, graph 0 to X2, graph 1").
std::vector<std::pair<double, double>> shaded(const std::string& figure) {
  std::vector<std::pair<double, double>> spans;
  const std::regex rect("rect from ([-0-9.eE+]+), graph 0 to ([-0-9.eE+]+), graph 1");
  for (auto it = std::sregex_iterator(figure.begin(), figure.end(), rect);
       it != std::sregex_iterator(); ++it) {
    spans.emplace_back(std::stod((*it)[1].str()), std::stod((*it)[2].str()));
  }
  return spans;
}

// Width and height from a PNG's IHDR.
std::pair<std::uint32_t, std::uint32_t> png_size(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  unsigned char header[24] = {};
  file.read(reinterpret_cast<char*>(header), sizeof(header));
  EXPECT_EQ(std::string(reinterpret_cast<const char*>(header + 12), 4), "IHDR") << path;
  const auto big_endian = [&header](int at) {
    return (std::uint32_t{header[at]} << 24) | (std::uint32_t{header[at + 1]} << 16) |
           (std::uint32_t{header[at + 2]} << 8) | std::uint32_t{header[at + 3]};
  };
  return {big_endian(16), big_endian(20)};
}

double number_after(const std::string& text, const std::string& label) {
  std::smatch found;
  if (!std::regex_search(text, found, std::regex(label + " ([-0-9.eE+]+) deg"))) return -1.0;
  return std::stod(found[1].str());
}

void expect_png(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  ASSERT_TRUE(file) << path;
  unsigned char magic[8] = {};
  file.read(reinterpret_cast<char*>(magic), sizeof(magic));
  const unsigned char png[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  EXPECT_EQ(std::memcmp(magic, png, sizeof(png)), 0) << path;
  EXPECT_GT(std::filesystem::file_size(path), 1000u) << path;
}

int run_command(const std::string& command) {
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(LoadTrace, DecodesEveryServoTopic) {
  TempDir dir;
  const TraceData data = load_trace(sine_trace(dir));
  EXPECT_EQ(data.experiment, "sine");
  EXPECT_EQ(data.run_controller, "dsftsc_feso");
  // From the experiment file's text in servo.config.
  EXPECT_EQ(data.metrics_from_s, std::optional<double>(1.0));
  EXPECT_EQ(data.rig.size(), 300u);
  EXPECT_EQ(data.reference.size(), 300u);
  EXPECT_EQ(data.estimate.size(), 300u);
  EXPECT_EQ(data.drive.size(), 300u);
  EXPECT_EQ(data.status.size(), 300u);
  ASSERT_EQ(data.outputs.count("dsftsc_feso"), 1u);
  EXPECT_EQ(data.outputs.at("dsftsc_feso").size(), 300u);
  EXPECT_EQ(data.controllers, std::vector<std::string>{"dsftsc_feso"});
  EXPECT_EQ(data.undecodable, 0u);
  EXPECT_FALSE(data.truncated);
  ASSERT_TRUE(data.speed_limit_rpm.has_value());
  EXPECT_NEAR(*data.speed_limit_rpm, 3000.0, 1e-3);
  ASSERT_TRUE(data.current_limit_a.has_value());
  EXPECT_DOUBLE_EQ(*data.current_limit_a, 20.0);
  EXPECT_EQ(data.rig[10].cycle, 10u);
  EXPECT_DOUBLE_EQ(data.rig[10].t, 0.010);
  EXPECT_TRUE(data.rig[10].truth_valid);
  EXPECT_EQ(data.status[0].state, 2);  // SUPERVISOR_RUNNING
  EXPECT_EQ(data.status[0].controller, 0);
}

TEST(WritePlots, WritesSixNonEmptyPngs) {
  TempDir dir;
  PlotOptions options;
  options.out_dir = dir.file("plots");
  // The .dat files and the script go under $TMPDIR: point it at a directory of our own.
  const std::string scratch = dir.file("scratch");
  std::filesystem::create_directories(scratch);
  const char* saved = std::getenv("TMPDIR");
  const std::string saved_tmpdir = saved != nullptr ? saved : "";
  ::setenv("TMPDIR", scratch.c_str(), 1);
  std::vector<std::string> pngs;
  try {
    pngs = plot_trace(sine_trace(dir), options);
  } catch (...) {
  }
  if (saved != nullptr) {
    ::setenv("TMPDIR", saved_tmpdir.c_str(), 1);
  } else {
    ::unsetenv("TMPDIR");
  }
  ASSERT_EQ(pngs.size(), 6u);
  for (std::size_t i = 0; i < pngs.size(); ++i) {
    EXPECT_EQ(std::filesystem::path(pngs[i]).filename().string(),
              std::string("sine_dsftsc_feso_") + kPlotNames[i] + ".png");
    expect_png(pngs[i]);
  }
  // Nothing is left behind.
  EXPECT_TRUE(std::filesystem::is_empty(scratch));
}

TEST(WritePlots, TheReferenceIsDrawnOverTheLoadPosition) {
  TempDir dir;
  PlotOptions options;
  options.out_dir = dir.file("plots");
  options.keep_dir = dir.file("kept");
  options.width = 900;
  options.height = 500;
  const std::vector<std::string> pngs = plot_trace(sine_trace(dir), options);
  ASSERT_EQ(pngs.size(), 6u);
  for (const std::string& png : pngs) {
    EXPECT_EQ(png_size(png), std::make_pair(std::uint32_t{900}, std::uint32_t{500})) << png;
  }
  // gnuplot draws the series in the order of the plot command.
  const std::vector<std::string> position = series_titles(
      figure_script(text_of(dir.file("kept/plots.gp")), "sine_dsftsc_feso_position.png"));
  const auto load = std::find(position.begin(), position.end(), "load position");
  const auto reference = std::find(position.begin(), position.end(), "reference");
  ASSERT_NE(load, position.end());
  ASSERT_NE(reference, position.end());
  EXPECT_LT(load - position.begin(), reference - position.begin());
}

// The sine run of dsftsc_feso past its unscored first second (metrics.from_s: 1.0).
TEST(WritePlots, AnExperimentRunIsTitledWithItsControllerAndItsScoredWindow) {
  TempDir dir;
  experiment::Score score;
  const std::string trace = sine_trace(dir, "dsftsc_feso", 1.5, &score);
  PlotOptions options;
  options.out_dir = dir.file("plots");
  options.keep_dir = dir.file("kept");
  const std::vector<std::string> pngs = plot_trace(trace, options);
  ASSERT_EQ(pngs.size(), 6u);
  const std::string script = text_of(dir.file("kept/plots.gp"));

  for (const std::string& png : pngs) {
    EXPECT_EQ(png_size(png), std::make_pair(std::uint32_t{1200}, std::uint32_t{700})) << png;
    const std::string name = std::filesystem::path(png).filename().string();
    EXPECT_EQ(title_of(figure_script(script, name)).rfind("sine / dsftsc_feso: ", 0), 0u)
        << name << ": " << title_of(figure_script(script, name));
  }

  // The error figure: the scored window shaded, its RMSE and MAE (max |e|) in the title, as
  // servo-experiment scores the run, and its y range from that window alone.
  const std::string error = figure_script(script, "sine_dsftsc_feso_tracking_error.png");
  const std::string title = title_of(error);
  const double rmse = number_after(title, "RMSE");
  const double mae = number_after(title, "MAE");
  EXPECT_NEAR(rmse, score.get("rmse_deg"), 0.005 * score.get("rmse_deg")) << title;
  EXPECT_NEAR(mae, score.get("mae_deg"), 0.005 * score.get("mae_deg")) << title;
  const std::vector<std::pair<double, double>> window = shaded(error);
  ASSERT_EQ(window.size(), 1u) << error;
  EXPECT_DOUBLE_EQ(window[0].first, 1.0);
  EXPECT_NEAR(window[0].second, 1.499, 1e-9);

  const TraceData data = load_trace(trace);
  double transient = 0.0;  // the largest |error| before the window, in degrees
  for (std::size_t i = 0; i < data.rig.size() && data.rig[i].t < 1.0; ++i) {
    transient = std::max(transient, std::abs(units::rad_to_deg(data.rig[i].load_position -
                                                               data.reference[i].position)));
  }
  ASSERT_GT(transient, 5.0 * mae);  // the start-up transient would dwarf the window
  std::smatch range;
  ASSERT_TRUE(
      std::regex_search(error, range, std::regex("set yrange \\[([-0-9.eE+]+):([-0-9.eE+]+)\\]")))
      << error;
  const double lo = std::stod(range[1].str());
  const double hi = std::stod(range[2].str());
  EXPECT_LT(lo, 0.0);
  EXPECT_GT(hi, 0.0);
  EXPECT_LT(-transient, lo);
  EXPECT_LT(hi, transient);
  EXPECT_LE(hi - lo, 4.0 * mae);
  EXPECT_GE(hi - lo, mae);
}

// servo-launch's runs record every controller; the figures are of the one that drives.
TEST(WritePlots, ALaunchRunIsDrawnForItsDrivingController) {
  TempDir dir;
  const std::string trace = launch_trace(dir, "dsc");
  PlotOptions options;
  options.out_dir = dir.file("plots");
  options.prefix = "dsc_";
  options.keep_dir = dir.file("kept");
  plot_trace(trace, options);
  const std::string script = text_of(dir.file("kept/plots.gp"));
  for (const char* name : kPlotNames) {
    const std::string title = title_of(figure_script(script, std::string("dsc_") + name + ".png"));
    EXPECT_EQ(title.rfind("sine / dsc: ", 0), 0u) << name << ": " << title;
    EXPECT_EQ(title.find("pid"), std::string::npos) << name << ": " << title;
    EXPECT_EQ(title.find("dsftsc"), std::string::npos) << name << ": " << title;
  }

  // Only the driving controller's current; the idle pid's +13 A is left out.
  const std::string current = figure_script(script, "dsc_current.png");
  EXPECT_TRUE(has_series(current, "drive current command (after limits)")) << current;
  EXPECT_TRUE(has_series(current, "dsc current command (before limits)")) << current;
  for (const char* idle : {"dsftsc", "dsftsc_feso", "pid"}) {
    EXPECT_FALSE(has_series(current, std::string(idle) + " current command (before limits)"))
        << current;
  }

  // The 50 ARMED cycles are shaded on every figure over time.
  for (const char* name : {"position", "tracking_error", "motor_speed", "current", "disturbance"}) {
    const std::string figure = figure_script(script, std::string("dsc_") + name + ".png");
    const std::vector<std::pair<double, double>> spans = shaded(figure);
    const auto armed = std::find_if(spans.begin(), spans.end(), [](const auto& span) {
      return span.first == 0.0 && std::abs(span.second - 0.050) < 1e-9;
    });
    EXPECT_NE(armed, spans.end()) << name << ":\n" << figure;
  }

  // --all-currents: every controller's.
  options.all_currents = true;
  plot_trace(trace, options);
  const std::string all = figure_script(text_of(dir.file("kept/plots.gp")), "dsc_current.png");
  EXPECT_TRUE(has_series(all, "dsc current command (before limits)")) << all;
  for (const char* idle : {"dsftsc", "dsftsc_feso", "pid"}) {
    EXPECT_TRUE(has_series(all, std::string(idle) + " current command (before limits, idle)"))
        << all;
  }
}

// A run the watchdog switched to pid is titled with both, and draws each while it was active.
TEST(WritePlots, ASwitchedRunNamesEachControllerThatDrove) {
  TempDir dir;
  PlotOptions options;
  options.out_dir = dir.file("plots");
  options.prefix = "s_";
  options.keep_dir = dir.file("kept");
  plot_trace(launch_trace(dir, "dsc", true, "pid"), options);
  const std::string script = text_of(dir.file("kept/plots.gp"));
  const std::string title = title_of(figure_script(script, "s_position.png"));
  EXPECT_EQ(title.rfind("sine / dsc, pid from 0.15 s: ", 0), 0u) << title;
  const std::string current = figure_script(script, "s_current.png");
  EXPECT_TRUE(has_series(current, "dsc current command (before limits, while active)")) << current;
  EXPECT_TRUE(has_series(current, "pid current command (before limits, while active)")) << current;
  EXPECT_FALSE(has_series(current, "dsftsc current command (before limits)")) << current;
}

// Without SupervisorStatus nothing is shaded as not RUNNING, and nothing fails.
TEST(WritePlots, ATraceWithoutSupervisorStatusIsNotShaded) {
  TempDir dir;
  const std::string trace = launch_trace(dir, "dsftsc_feso", false);
  PlotOptions options;
  options.out_dir = dir.file("plots");
  options.prefix = "x_";
  options.keep_dir = dir.file("kept");
  const std::vector<std::string> pngs = plot_trace(trace, options);
  for (const std::string& png : pngs) expect_png(png);
  const std::string script = text_of(dir.file("kept/plots.gp"));
  EXPECT_TRUE(shaded(figure_script(script, "x_position.png")).empty());
  EXPECT_TRUE(shaded(figure_script(script, "x_current.png")).empty());
  // 0.3 s: the window from 1 s is empty, so nothing is shaded or scored there
  // either.
  EXPECT_TRUE(shaded(figure_script(script, "x_tracking_error.png")).empty());
}

// A supervisor that stops publishing (stopped, hung) for 100 ms: that silence is shaded.
TEST(WritePlots, ASilenceOfTheSupervisorIsShaded) {
  TempDir dir;
  PlotOptions options;
  options.out_dir = dir.file("plots");
  options.prefix = "q_";
  options.keep_dir = dir.file("kept");
  plot_trace(launch_trace(dir, "dsc", true, {}, true), options);
  const std::string figure = figure_script(text_of(dir.file("kept/plots.gp")), "q_position.png");
  const std::vector<std::pair<double, double>> spans = shaded(figure);
  // ARMED [0, 0.05), then silent from one period after the last status before the gap (0.149)
  // to the first after it (0.25).
  ASSERT_EQ(spans.size(), 2u) << figure;
  EXPECT_NEAR(spans[1].first, 0.150, 1e-9);
  EXPECT_NEAR(spans[1].second, 0.250, 1e-9);
  EXPECT_TRUE(has_series(figure, "no supervisor status")) << figure;
  EXPECT_TRUE(has_series(figure, "supervisor not RUNNING")) << figure;
}

TEST(WritePlots, ATraceWithoutMessagesStillGivesSixPngs) {
  TempDir dir;
  trace::TraceRecorderOptions options;
  options.output_stem = dir.file("empty");
  options.threading = trace::WriterThreading::kCallerDriven;
  std::string path;
  {
    trace::TraceRecorder recorder(options);
    wire::TraceSession session(recorder, {"pid"});
    ASSERT_TRUE(recorder.start());
    ASSERT_TRUE(recorder.close());
    path = recorder.files().front();
  }
  const TraceData data = load_trace(path);
  EXPECT_TRUE(data.run_controller.empty());
  EXPECT_FALSE(data.metrics_from_s.has_value());  // no experiment file in the trace
  PlotOptions plot;
  plot.out_dir = dir.file("plots");
  plot.prefix = "e-";
  const std::vector<std::string> pngs = plot_trace(path, plot);
  ASSERT_EQ(pngs.size(), 6u);
  for (const std::string& png : pngs) expect_png(png);
  EXPECT_EQ(std::filesystem::path(pngs[0]).filename().string(), "e-position.png");
}

TEST(WritePlots, AFailingGnuplotIsReported) {
  TempDir dir;
  PlotOptions options;
  options.out_dir = dir.file("plots");
  options.gnuplot = "/nonexistent/gnuplot";
  try {
    plot_trace(sine_trace(dir), options);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/gnuplot"), std::string::npos) << e.what();
  }
  options.gnuplot = "false";  // runs, exits 1
  EXPECT_THROW(plot_trace(dir.file("sine_dsftsc_feso.mcap"), options), std::runtime_error);
}

TEST(LoadTrace, RefusesWhatIsNotATrace) {
  TempDir dir;
  std::ofstream(dir.file("bad.mcap")) << "not an mcap file";
  EXPECT_THROW(load_trace(dir.file("bad.mcap")), std::runtime_error);
  EXPECT_THROW(load_trace(dir.file("absent.mcap")), std::runtime_error);
}

TEST(ServoPlot, CommandLine) {
  TempDir dir;
  const std::string exe = SERVO_PLOT_EXE;
  const std::string log = dir.file("log.txt");
  EXPECT_EQ(run_command(exe + " --help > " + log), 0);
  std::ifstream help(log);
  const std::string usage((std::istreambuf_iterator<char>(help)), std::istreambuf_iterator<char>());
  EXPECT_NE(usage.find("usage: servo-plot"), std::string::npos);

  EXPECT_EQ(run_command(exe + " > " + log + " 2>&1"), 2);
  EXPECT_EQ(run_command(exe + " x.mcap --bogus > " + log + " 2>&1"), 2);
  EXPECT_EQ(run_command(exe + " " + dir.file("absent.mcap") + " --out " + dir.file("p") + " > " +
                        log + " 2>&1"),
            1);

  const std::string trace = sine_trace(dir, "pid");
  ASSERT_EQ(
      run_command(exe + " " + trace + " --out " + dir.file("cli") +
                  " --speed-limit-rpm 2500 --current-limit-a 15 --all-currents > " + log + " 2>&1"),
      0);
  for (const char* name : kPlotNames) {
    expect_png(dir.file(std::string("cli/sine_pid_") + name + ".png"));
  }
}

}  // namespace
}  // namespace servo::plot
