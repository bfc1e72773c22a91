#include "launch/reporting.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "wire/enum_names.h"

namespace servo::launch {

double percentile(std::vector<double> values, double p) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const size_t rank = static_cast<size_t>(std::ceil(p * static_cast<double>(values.size())));
  return values[std::clamp<size_t>(rank, 1, values.size()) - 1];
}

LatencySummary summarize_latencies(const std::vector<double>& latencies_us) {
  LatencySummary s;
  if (latencies_us.empty()) return s;
  const auto [lo, hi] = std::minmax_element(latencies_us.begin(), latencies_us.end());
  s.min = *lo;
  s.max = *hi;
  s.median = percentile(latencies_us, 0.5);
  s.p99 = percentile(latencies_us, 0.99);
  s.p999 = percentile(latencies_us, 0.999);
  return s;
}

nlohmann::ordered_json status_document(const RunCollector& collector,
                                       const std::vector<std::string>& controllers) {
  const SupervisorStatus& s = collector.last_status();
  nlohmann::ordered_json doc;
  doc["cycle"] = s.cycle();
  doc["state"] = static_cast<int>(s.state());
  doc["state_name"] = wire::name_of(s.state());
  doc["active_controller"] = s.active_controller().to_string();
  doc["current_limit_hits"] = s.current_limit_hits();
  doc["speed_limit_hits"] = s.speed_limit_hits();
  doc["rejected_samples"] = s.rejected_samples();
  doc["trips"] = s.trips();
  doc["switch_count"] = s.switches();
  doc["fault_reason"] = s.fault_reason().to_string();
  doc["switches"] = nlohmann::ordered_json::array();
  for (const auto& sw : collector.switches()) {
    doc["switches"].push_back({{"cycle", sw.cycle}, {"from", sw.from}, {"to", sw.to}});
  }
  doc["last_output_cycle"] = nlohmann::ordered_json::object();
  for (const auto& id : controllers) doc["last_output_cycle"][id] = collector.last_output_cycle(id);
  return doc;
}

std::vector<std::pair<std::uint64_t, std::string>> driven_by(const std::string& active,
                                                             const nlohmann::ordered_json& status) {
  std::vector<std::pair<std::uint64_t, std::string>> spans;
  const auto switches = status.find("switches");
  if (switches == status.end() || switches->empty()) return spans;
  spans.emplace_back(0, active);
  for (const auto& sw : *switches)
    spans.emplace_back(sw.at("cycle").get<std::uint64_t>(), sw.at("to").get<std::string>());
  return spans;
}

TimingReport::TimingReport(bool realtime) {
  doc_["mode"] = realtime ? "realtime" : "lockstep";
  doc_["runs"] = nlohmann::ordered_json::object();
}

void TimingReport::add(const std::string& controller, const RunTiming& t) {
  doc_["runs"][controller] = {{"deadline_misses", t.deadline_misses},
                              {"latency_min_us", t.latency_us.min},
                              {"latency_median_us", t.latency_us.median},
                              {"latency_p99_us", t.latency_us.p99},
                              {"latency_p999_us", t.latency_us.p999},
                              {"latency_max_us", t.latency_us.max},
                              {"cycles", t.cycles},
                              {"incomplete_cycles", t.incomplete_cycles}};
}

std::string realtime_summary_line(const std::string& controller, const RunTiming& t) {
  char line[256];
  std::snprintf(line, sizeof line,
                "%s: deadline misses %lu, release-to-command latency us: min %.1f median %.1f "
                "p99 %.1f max %.1f\n",
                controller.c_str(), t.deadline_misses, t.latency_us.min, t.latency_us.median,
                t.latency_us.p99, t.latency_us.max);
  return line;
}

}  // namespace servo::launch
