// servo-plot: PNG plots of a servo MCAP trace (servo-experiment --trace, or any recording of the
// servo topics).
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <stdexcept>
#include <string>

#include "plot/trace_plots.h"
#include "runtime/logging.h"

namespace {

constexpr const char* kUsage =
    "usage: servo-plot FILE.mcap --out DIR [--prefix TEXT] [--speed-limit-rpm RPM]\n"
    "                  [--current-limit-a A] [--gnuplot PROGRAM]\n"
    "Decodes the servo topics of FILE.mcap (RigState, Reference, ControllerOutput,\n"
    "DisturbanceEstimate, DriveCommand, SupervisorStatus) and writes six PNGs with gnuplot:\n"
    "  DIR/<prefix>position.png        load position and reference [deg]\n"
    "  DIR/<prefix>tracking_error.png  load position - reference [deg]\n"
    "  DIR/<prefix>motor_speed.png     motor speed and its limit [RPM]\n"
    "  DIR/<prefix>current.png         current commands and the current limit [A]\n"
    "  DIR/<prefix>disturbance.png     FESO z5 and the true lumped disturbance [rad/s^4]\n"
    "  DIR/<prefix>supervisor.png      supervisor state and active controller\n"
    "<prefix> defaults to the trace's file name without .mcap, then '_'. The limit lines\n"
    "come from the options, else the trace's servo.run metadata, else 3000 RPM and 20 A.\n"
    "Exit status: 0 written, 1 the trace or gnuplot failed, 2 bad usage.\n";

double positive(const std::string& option, const std::string& text) {
  std::size_t used = 0;
  const double value = std::stod(text, &used);
  if (used != text.size() || !(value > 0.0)) {
    throw std::invalid_argument(option + " needs a positive number, not '" + text + "'");
  }
  return value;
}

}  // namespace

int main(int argc, char** argv) {
  servo::runtime::configure_logging("servo-plot");
  servo::plot::PlotOptions options;
  options.out_dir.clear();
  std::string trace;
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      auto value = [&]() -> std::string {
        if (i + 1 >= argc) throw std::invalid_argument(a + " needs a value");
        return argv[++i];
      };
      if (a == "--help" || a == "-h") {
        std::fputs(kUsage, stdout);
        return 0;
      } else if (a == "--out") {
        options.out_dir = value();
      } else if (a == "--prefix") {
        options.prefix = value();
      } else if (a == "--speed-limit-rpm") {
        options.speed_limit_rpm = positive(a, value());
      } else if (a == "--current-limit-a") {
        options.current_limit_a = positive(a, value());
      } else if (a == "--gnuplot") {
        options.gnuplot = value();
      } else if (!a.empty() && a[0] == '-') {
        throw std::invalid_argument("unknown option " + a);
      } else if (trace.empty()) {
        trace = a;
      } else {
        throw std::invalid_argument("one trace file at a time (got " + trace + " and " + a + ")");
      }
    }
    if (trace.empty() || options.out_dir.empty()) {
      throw std::invalid_argument("FILE.mcap and --out DIR are required");
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "servo-plot: %s\n%s", e.what(), kUsage);
    return 2;
  }
  try {
    const servo::plot::TraceData data = servo::plot::load_trace(trace);
    if (data.truncated) {
      std::fprintf(stderr,
                   "servo-plot: %s ends before its footer (a recording cut short): "
                   "plotting its complete chunks\n",
                   trace.c_str());
    }
    if (data.undecodable > 0) {
      std::fprintf(stderr, "servo-plot: %llu messages did not decode and are left out\n",
                   static_cast<unsigned long long>(data.undecodable));
    }
    for (const std::string& png : servo::plot::write_plots(data, options)) {
      std::printf("%s\n", png.c_str());
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "servo-plot: %s\n", e.what());
    return 1;
  }
  return 0;
}
