#pragma once
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <limits>

namespace servo::service {

// Takes samples from `reader` into `out` until the one of `cycle` arrives or
// `deadline` passes; older ones are kept as the newest known. A later one
// means this process is behind: it is kept, and the wait gives up. A
// deadline already past polls what has arrived. True when `out` holds the
// sample of `cycle`.
template <class Reader, class Sample>
bool take_cycle(Reader& reader, Sample& out, std::uint64_t cycle,
                std::chrono::steady_clock::time_point deadline) {
  while (true) {
    if (out.cycle() == cycle) return true;
    const auto now = std::chrono::steady_clock::now();
    Sample s;
    if (now >= deadline) {
      while (out.cycle() != cycle && reader.take(s)) {
        out = s;
        if (s.cycle() > cycle) break;
      }
      return out.cycle() == cycle;
    }
    if (reader.wait_take(
            s, std::min<std::chrono::nanoseconds>(deadline - now, std::chrono::milliseconds(20)))) {
      out = s;
      if (s.cycle() > cycle) return false;
    }
  }
}

// A lockstep input of `cycle`: waited for until `deadline`, or, once `lost`
// (it did not come within a whole wait), only polled until it comes back, so
// a dead publisher costs one wait, not one a cycle. True when `out` holds
// the sample of `cycle`; `lost` is what the next cycle starts from.
template <class Reader, class Sample>
bool take_lockstep_input(Reader& reader, Sample& out, std::uint64_t cycle,
                         std::chrono::steady_clock::time_point deadline, bool& lost) {
  const bool fresh =
      take_cycle(reader, out, cycle, lost ? std::chrono::steady_clock::now() : deadline);
  lost = !fresh;
  return fresh;
}

}  // namespace servo::service
