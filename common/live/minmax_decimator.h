// Min/max decimation of one topic for a slow live view: each interval of `interval_ns` of log
// time becomes two messages of the topic's own type, the first carrying every field's minimum
// over the interval and the second its maximum, so a plot of any field keeps every spike.
//
// Intervals are k = [k*T, (k+1)*T) by log time. A sample in a later interval closes the open one:
// it yields its min message (log time: the interval's earliest sample) then its max message (log
// time: its latest), or, when the interval held a single sample, that sample once. flush() closes
// the open interval. A sample in an earlier interval than the open one (log time went back: a
// restarted run, a replay) also closes the open interval, then starts afresh from that sample, so
// nothing is lost and the output's times go back exactly where the input's did; it is counted
// (time_regressions()).
//
// Field rules: integers, chars, octets and enums by value; float and double by value, except that
// a NaN anywhere in the interval is in both messages (a NaN is never hidden); boolean: the min is
// "all true", the max "any true"; string: the interval's last value in both.
//
// Output bytes are the layout's encoding (CdrLayout::encode) in the byte order of the interval's
// last sample, options bytes 0, so they decode with the same layout and with Fast CDR.
//
// A sample that does not decode is refused (push() returns false) and counted (rejected()); it
// neither opens nor closes an interval. Pure: no clocks, no I/O; one thread at a time. Once its
// buffers have grown to the largest samples and the caller pops what is ready after each push, it
// allocates nothing per sample (pop() swaps buffers with the caller's message).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "live/cdr_layout.h"

namespace servo::live {

struct DecimatedMessage {
  std::uint64_t log_time_ns = 0;
  std::vector<std::uint8_t> bytes;  // encapsulation header included
};

class MinMaxDecimator {
 public:
  // Throws std::invalid_argument for a zero interval. Copies the layout.
  MinMaxDecimator(const CdrLayout& layout, std::uint64_t interval_ns);

  // Takes one sample (its bytes with the encapsulation header). False when they do not decode
  // with the layout: counted, and nothing else changes.
  bool push(std::uint64_t log_time_ns, const std::uint8_t* bytes, std::size_t size);
  // Closes the open interval, if any, so its messages are ready.
  void flush();

  // The oldest ready message, into `out` (whose buffer is swapped in for reuse). False when none.
  // Ready messages wait until popped, without bound: a push yields at most two, so a caller that
  // pops after each push never holds more than two.
  bool pop(DecimatedMessage& out);
  std::size_t ready() const { return ready_count_ - ready_head_; }

  std::uint64_t interval_ns() const { return interval_ns_; }
  const CdrLayout& layout() const { return layout_; }
  std::uint64_t rejected() const { return rejected_; }
  std::uint64_t time_regressions() const { return time_regressions_; }

 private:
  void open(std::uint64_t interval, std::uint64_t log_time_ns);
  void accumulate(std::uint64_t log_time_ns);
  void close();
  void emit(std::uint64_t log_time_ns, const CdrSample& sample);

  CdrLayout layout_;
  std::uint64_t interval_ns_;

  CdrSample decoded_;  // the sample being pushed
  bool is_open_ = false;
  std::uint64_t open_interval_ = 0;
  std::size_t samples_ = 0;
  std::uint64_t earliest_ns_ = 0;
  std::uint64_t latest_ns_ = 0;
  CdrSample min_;
  CdrSample max_;

  // Ready messages are ready_[ready_head_, ready_count_); slots past them keep their buffers.
  std::vector<DecimatedMessage> ready_;
  std::size_t ready_head_ = 0;
  std::size_t ready_count_ = 0;

  std::uint64_t rejected_ = 0;
  std::uint64_t time_regressions_ = 0;
};

}  // namespace servo::live
