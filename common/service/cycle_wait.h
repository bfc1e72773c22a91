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

// A reader that remembers whether it gave anything: a sample of any cycle
// shows its publisher alive.
template <class Reader>
struct HeardReader {
  Reader& reader;
  bool heard = false;
  template <class Sample>
  bool take(Sample& s) {
    const bool got = reader.take(s);
    heard = heard || got;
    return got;
  }
  template <class Sample, class Duration>
  bool wait_take(Sample& s, Duration timeout) {
    const bool got = reader.wait_take(s, timeout);
    heard = heard || got;
    return got;
  }
};

// A lockstep input of `cycle`, which a process either has exactly or waits
// for: waited for until `deadline`; once `lost` (a whole wait passed without
// it: the caller declares it), only polled, so that a dead publisher costs
// one wait, not one a cycle; and waited for again, in this very cycle, as
// soon as anything from its publisher arrives (restarted, or back from a
// stall), so that it is taken back at its first sample and never by the
// luck of a poll racing the sample in flight. True when `out` holds the
// sample of `cycle`; `lost` is what the next cycle starts from. A later
// sample means this process is behind: it is kept, the input is not lost.
template <class Reader, class Sample>
bool take_lockstep_input(Reader& reader, Sample& out, std::uint64_t cycle,
                         std::chrono::steady_clock::time_point deadline, bool& lost) {
  HeardReader<Reader> heard{reader};
  if (lost) {
    if (take_cycle(heard, out, cycle, std::chrono::steady_clock::time_point::min())) {
      lost = false;
      return true;
    }
    if (!heard.heard) return false;  // still silent
    lost = false;
    if (out.cycle() > cycle) return false;
  }
  const bool fresh = take_cycle(heard, out, cycle, deadline);
  lost = !fresh && !(heard.heard && out.cycle() > cycle);
  return fresh;
}

}  // namespace servo::service
