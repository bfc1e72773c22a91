#pragma once
#include <algorithm>
#include <chrono>
#include <cstdint>

namespace servo::service {

// Takes samples from `reader` into `out` until the one of `cycle` arrives or
// `deadline` passes; older ones are kept as the newest known. A later one
// means this process is behind: it is kept, and the wait gives up. True when
// `out` holds the sample of `cycle`.
template <class Reader, class Sample>
bool take_cycle(Reader& reader, Sample& out, std::uint64_t cycle,
                std::chrono::steady_clock::time_point deadline) {
  while (true) {
    if (out.cycle() == cycle) return true;
    const auto now = std::chrono::steady_clock::now();
    if (now >= deadline) return false;
    Sample s;
    if (reader.wait_take(
            s, std::min<std::chrono::nanoseconds>(deadline - now, std::chrono::milliseconds(20)))) {
      out = s;
      if (s.cycle() > cycle) return false;
    }
  }
}

}  // namespace servo::service
