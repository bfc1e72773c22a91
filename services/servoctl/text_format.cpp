#include "servoctl/text_format.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <system_error>

#include "wire/enum_names.h"

namespace servo::servoctl {

namespace {

// Builds one field=value line.
class Line {
 public:
  Line& u(const char* name, unsigned long long v) { return raw(name, std::to_string(v)); }
  Line& i(const char* name, long long v) { return raw(name, std::to_string(v)); }
  Line& d(const char* name, double v) { return raw(name, format_double(v)); }
  Line& b(const char* name, bool v) { return raw(name, v ? "true" : "false"); }
  Line& s(const char* name, std::string_view v) { return raw(name, quote_if_needed(v)); }
  Line& e(const char* name, const char* v) { return raw(name, v); }
  std::string str() const { return text_; }

 private:
  Line& raw(const char* name, const std::string& value) {
    if (!text_.empty()) text_ += ' ';
    text_ += name;
    text_ += '=';
    text_ += value;
    return *this;
  }
  std::string text_;
};

template <size_t N>
std::string_view view(const eprosima::fastrtps::fixed_string<N>& s) {
  return std::string_view(s.c_str(), s.size());
}

std::string counts(unsigned long v) { return std::to_string(v); }

}  // namespace

std::string format_double(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, value);
  if (r.ec != std::errc()) return "?";
  return std::string(buf, r.ptr);
}

std::string quote_if_needed(std::string_view text) {
  bool plain = !text.empty();
  for (unsigned char c : text)
    if (c <= ' ' || c == '=' || c == '"' || c == '\\' || c == 0x7f) plain = false;
  if (plain) return std::string(text);
  std::string out = "\"";
  for (unsigned char c : text) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (c < ' ' || c == 0x7f) {
          char hex[8];
          std::snprintf(hex, sizeof hex, "\\x%02x", c);
          out += hex;
        } else {
          out += static_cast<char>(c);
        }
    }
  }
  return out + "\"";
}

std::string to_line(const RigState& s) {
  return Line()
      .u("cycle", s.cycle())
      .d("time_s", s.time_s())
      .d("motor_position", s.motor_position())
      .d("motor_speed", s.motor_speed())
      .d("load_position", s.load_position())
      .d("load_speed", s.load_speed())
      .d("measured_current", s.measured_current())
      .b("truth_valid", s.truth_valid())
      .d("true_disturbance_torque", s.true_disturbance_torque())
      .d("true_lumped_disturbance", s.true_lumped_disturbance())
      .u("rejected_commands", s.rejected_commands())
      .u("deadline_misses", s.deadline_misses())
      .d("command_latency_us", s.command_latency_us())
      .str();
}

std::string to_line(const DriveCommand& s) {
  return Line()
      .u("cycle", s.cycle())
      .d("time_s", s.time_s())
      .d("current_command", s.current_command())
      .b("enable", s.enable())
      .e("mode", wire::idl_name_of(s.mode()))
      .str();
}

std::string to_line(const DisturbanceEstimate& s) {
  return Line()
      .u("cycle", s.cycle())
      .d("time_s", s.time_s())
      .d("z1", s.z1())
      .d("z2", s.z2())
      .d("z3", s.z3())
      .d("z4", s.z4())
      .d("z5", s.z5())
      .d("compensation_current", s.compensation_current())
      .str();
}

std::string to_line(const Reference& s) {
  return Line()
      .u("cycle", s.cycle())
      .d("time_s", s.time_s())
      .d("position", s.position())
      .d("velocity", s.velocity())
      .d("acceleration", s.acceleration())
      .str();
}

std::string to_line(const SupervisorStatus& s) {
  return Line()
      .u("cycle", s.cycle())
      .d("time_s", s.time_s())
      .e("state", wire::idl_name_of(s.state()))
      .s("active_controller", view(s.active_controller()))
      .u("current_limit_hits", s.current_limit_hits())
      .u("speed_limit_hits", s.speed_limit_hits())
      .u("rejected_samples", s.rejected_samples())
      .u("trips", s.trips())
      .u("switches", s.switches())
      .s("fault_reason", view(s.fault_reason()))
      .u("deadline_misses", s.deadline_misses())
      .d("latency_min_us", s.latency_min_us())
      .d("latency_median_us", s.latency_median_us())
      .d("latency_p99_us", s.latency_p99_us())
      .d("latency_max_us", s.latency_max_us())
      .str();
}

std::string to_line(const OperatorCommand& s) {
  return Line()
      .u("sequence", s.sequence())
      .e("action", wire::idl_name_of(s.action()))
      .s("controller_id", view(s.controller_id()))
      .str();
}

std::string to_line(const ServiceStatus& s) {
  return Line()
      .s("name", view(s.name()))
      .i("pid", s.pid())
      .b("ready", s.ready())
      .u("cycle", s.cycle())
      .u("deadline_misses", s.deadline_misses())
      .s("detail", view(s.detail()))
      .str();
}

std::string to_line(const ControllerOutput& s) {
  return Line()
      .u("cycle", s.cycle())
      .d("time_s", s.time_s())
      .s("controller_id", view(s.controller_id()))
      .d("speed_command", s.speed_command())
      .d("current_command", s.current_command())
      .d("position_error", s.position_error())
      .d("epsilon", s.epsilon())
      .d("varsigma", s.varsigma())
      .d("rho1", s.rho1())
      .d("rho2", s.rho2())
      .d("sigma0", s.sigma0())
      .d("compensation_current", s.compensation_current())
      .b("valid", s.valid())
      .str();
}

std::string status_block(const SupervisorStatus& s) {
  char buf[512];
  std::string out;
  auto row = [&](const char* name, const std::string& value) {
    std::snprintf(buf, sizeof buf, "  %-19s%s\n", name, value.c_str());
    out += buf;
  };
  std::snprintf(buf, sizeof buf, "supervisor status at cycle %llu (t = %.3f s)\n",
                static_cast<unsigned long long>(s.cycle()), s.time_s());
  out += buf;
  row("state", wire::name_of(s.state()));
  row("active controller", s.active_controller().size() ? s.active_controller().to_string() : "-");
  row("limit hits",
      "current " + counts(s.current_limit_hits()) + ", speed " + counts(s.speed_limit_hits()));
  row("rejected samples", counts(s.rejected_samples()));
  row("trips", counts(s.trips()));
  row("switches", counts(s.switches()));
  row("fault reason", s.fault_reason().size() ? s.fault_reason().to_string() : "-");
  row("deadline misses", counts(s.deadline_misses()));
  if (s.latency_max_us() > 0.0) {
    std::snprintf(buf, sizeof buf, "min %.1f, median %.1f, p99 %.1f, max %.1f", s.latency_min_us(),
                  s.latency_median_us(), s.latency_p99_us(), s.latency_max_us());
    row("latency (us)", buf);
  } else {
    // Lockstep has no release-to-command latency; real time fills it every 100 cycles.
    row("latency (us)", "none measured");
  }
  return out;
}

std::string service_table(std::vector<ServiceStatus> services) {
  std::sort(services.begin(), services.end(), [](const ServiceStatus& a, const ServiceStatus& b) {
    return a.name().to_string() < b.name().to_string();
  });
  size_t width = 4;  // "NAME"
  for (const auto& s : services) width = std::max(width, s.name().size());
  char buf[512];
  std::string out;
  const int w = static_cast<int>(width);
  std::snprintf(buf, sizeof buf, "%-*s  %8s  %-5s  %12s  %6s  %s\n", w, "NAME", "PID", "READY",
                "CYCLE", "MISSES", "DETAIL");
  out += buf;
  for (const auto& s : services) {
    std::snprintf(buf, sizeof buf, "%-*s  %8d  %-5s  %12llu  %6lu  %s\n", w, s.name().c_str(),
                  static_cast<int>(s.pid()), s.ready() ? "yes" : "no",
                  static_cast<unsigned long long>(s.cycle()),
                  static_cast<unsigned long>(s.deadline_misses()),
                  s.detail().size() ? s.detail().c_str() : "-");
    out += buf;
  }
  return out;
}

}  // namespace servo::servoctl
