#pragma once
// What servo-launch writes about its runs besides metrics.json and the CSVs: each run's
// status file, the loop's timing figures, and the line it prints for a real-time run.
#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "experiment/json_file.h"
#include "launch/run_collector.h"

namespace servo::launch {

// Release-to-command latency of one run, in microseconds; all 0 when no cycle reported one.
struct LatencySummary {
  double min = 0.0, median = 0.0, p99 = 0.0, p999 = 0.0, max = 0.0;
};

// The nearest-rank percentile `p` (0..1) of `values`; 0 when empty.
double percentile(std::vector<double> values, double p);
LatencySummary summarize_latencies(const std::vector<double>& latencies_us);

// DIR/<controller>_status.json: the last SupervisorStatus, the switches, and the last cycle
// each controller published.
nlohmann::ordered_json status_document(const RunCollector& collector,
                                       const std::vector<std::string>& controllers);

// Who drove a run started with `active`, as (first cycle, controller), from
// its status document's switches; empty when `active` drove it alone.
std::vector<std::pair<std::uint64_t, std::string>> driven_by(const std::string& active,
                                                             const nlohmann::ordered_json& status);

// One run's figures in DIR/timing.json.
struct RunTiming {
  unsigned long deadline_misses = 0;
  LatencySummary latency_us;
  size_t cycles = 0;           // cycles scored
  long incomplete_cycles = 0;  // real-time: cycles with a sample lost
};

// DIR/timing.json: {"mode": "lockstep"|"realtime", "runs": {ID: {...}}}.
class TimingReport {
 public:
  explicit TimingReport(bool realtime);
  void add(const std::string& controller, const RunTiming& timing);
  const nlohmann::ordered_json& document() const { return doc_; }

 private:
  nlohmann::ordered_json doc_;
};

// "ID: deadline misses N, release-to-command latency us: min .. median .. p99 .. max ..".
std::string realtime_summary_line(const std::string& controller, const RunTiming& timing);

using experiment::write_json_file;

}  // namespace servo::launch
