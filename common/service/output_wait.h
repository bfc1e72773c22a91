#pragma once
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <limits>

#include "components/cycle_samples.h"
#include "idl/ControllerOutput.h"
#include "wire/component_conversions.h"

namespace servo::service {

// One controller's outputs as the supervisor holds them.
struct OutputSlot {
  static constexpr std::uint64_t kNoCycle = std::numeric_limits<std::uint64_t>::max();
  // The newest output of a cycle stepped already or being stepped.
  components::ControllerOutputSample latest;
  // An output for a cycle not stepped yet (a controller polled while the
  // supervisor was still on an earlier one): kept for its cycle. Dropped, a
  // restarted controller that runs ahead never counted as present.
  components::ControllerOutputSample ahead;
  // Cycles in a row stepped without this controller's output.
  int silent = 0;
  // Its outputs came from a new writer (the process was replaced) since the
  // core was last given one of them: set here, cleared by the supervisor
  // once a step had the restarted controller's output of its cycle.
  bool restarted = false;
  std::uint64_t writer_changes = 0;
  OutputSlot() {
    latest.cycle = kNoCycle;
    ahead.cycle = kNoCycle;
  }
  bool has_latest() const { return latest.cycle != kNoCycle; }
};

// Takes `reader`'s outputs (servo::ControllerOutput) into `slot` for the
// supervisor's step of `cycle`: waits until `deadline` when `wanted`, and
// only polls a controller silent for `silent_limit` cycles, so that a dead
// process costs the run that many waits, not one a cycle. A silent
// controller that is heard again (any output arrived: restarted, or back
// from a stall) is waited for again at once: polled only, a restarted
// fallback whose every output came an instant after the poll was never
// taken back (faults.fallback.lockstep). True when the output of `cycle` is
// present.
template <class Reader>
bool collect_output(Reader& reader, OutputSlot& slot, std::uint64_t cycle,
                    std::chrono::steady_clock::time_point deadline, bool wanted, int silent_limit) {
  using std::chrono::steady_clock;
  bool poll_only = !wanted || slot.silent >= silent_limit;
  if (slot.ahead.cycle != OutputSlot::kNoCycle && slot.ahead.cycle <= cycle) {
    slot.latest = slot.ahead;
    slot.ahead.cycle = OutputSlot::kNoCycle;
  }
  auto keep = [&](const servo::ControllerOutput& o) {
    if (o.cycle() <= cycle)
      slot.latest = wire::to_sample(o);
    else
      slot.ahead = wire::to_sample(o);
  };
  while (slot.latest.cycle != cycle) {
    const auto now = steady_clock::now();
    servo::ControllerOutput o;
    if (now >= deadline || poll_only) {
      bool heard = false;
      while (reader.take(o)) {
        keep(o);
        heard = true;
      }
      const bool comes_later =
          slot.latest.cycle != cycle && slot.ahead.cycle == OutputSlot::kNoCycle;
      if (poll_only && wanted && heard && now < deadline && comes_later) {
        poll_only = false;  // alive: its output of this cycle is on its way
        continue;
      }
      break;
    }
    if (reader.wait_take(
            o, std::min<steady_clock::duration>(deadline - now, std::chrono::milliseconds(20)))) {
      keep(o);
      if (o.cycle() >= cycle) break;
    }
  }
  if (reader.writer_changes() != slot.writer_changes) {
    slot.writer_changes = reader.writer_changes();
    slot.restarted = true;
  }
  const bool present = slot.latest.cycle == cycle;
  slot.silent = present ? 0 : slot.silent + 1;
  return present;
}

}  // namespace servo::service
