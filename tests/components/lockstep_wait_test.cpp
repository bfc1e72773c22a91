// The lockstep waits of the service mains (common/service/cycle_wait.h,
// output_wait.h) on a scripted reader, no DDS: a process either has the
// sample of cycle k or waits for it, and a publisher that was lost is taken
// back by its first sample, never by the luck of a poll.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <deque>
#include <limits>
#include <thread>

#include "idl/ControllerOutput.h"
#include "service/cycle_wait.h"
#include "service/output_wait.h"

namespace servo::service {
namespace {

using std::chrono::milliseconds;
using std::chrono::steady_clock;

// A sample with its cycle, as every bus message carries one.
struct Sample {
  std::uint64_t c = std::numeric_limits<std::uint64_t>::max();  // none yet
  std::uint64_t cycle() const { return c; }
};

// What has arrived is there for take(); what is in flight arrives only
// during a wait, as a sample sent an instant after a poll does. Each sample
// comes from the writer current when it was sent (replace_writer: its
// process restarted).
template <class T>
class ScriptedReader {
 public:
  void arrived(const T& s) { arrived_.push_back({s, writer_}); }
  void in_flight(const T& s) { in_flight_.push_back({s, writer_}); }
  void replace_writer() { ++writer_; }
  // The next cycle: whatever was in flight has arrived by then.
  void land() {
    while (!in_flight_.empty()) {
      arrived_.push_back(in_flight_.front());
      in_flight_.pop_front();
    }
  }
  bool take(T& out) {
    if (arrived_.empty()) return false;
    taken(arrived_.front());
    out = arrived_.front().sample;
    arrived_.pop_front();
    return true;
  }
  template <class Duration>
  bool wait_take(T& out, Duration timeout) {
    ++waits_;
    if (take(out)) return true;
    if (!in_flight_.empty()) {
      taken(in_flight_.front());
      out = in_flight_.front().sample;
      in_flight_.pop_front();
      return true;
    }
    std::this_thread::sleep_for(std::min<steady_clock::duration>(timeout, milliseconds(1)));
    return false;
  }

  int waits() const { return waits_; }
  std::uint64_t writer_changes() const { return writer_changes_; }

 private:
  struct Sent {
    T sample;
    int writer;
  };
  void taken(const Sent& s) {
    if (last_writer_ >= 0 && s.writer != last_writer_) ++writer_changes_;
    last_writer_ = s.writer;
  }
  std::deque<Sent> arrived_, in_flight_;
  int waits_ = 0;
  int writer_ = 0;
  int last_writer_ = -1;
  std::uint64_t writer_changes_ = 0;
};

Sample at(std::uint64_t cycle) { return Sample{cycle}; }

servo::ControllerOutput output_of(std::uint64_t cycle) {
  servo::ControllerOutput o;
  o.cycle(cycle);
  o.controller_id("pid");
  o.valid(true);
  return o;
}

TEST(LockstepInput, WaitsForTheSampleOfItsCycle) {
  ScriptedReader<Sample> reader;
  reader.arrived(at(9));
  reader.in_flight(at(10));
  Sample s;
  bool lost = false;
  EXPECT_TRUE(take_lockstep_input(reader, s, 10, steady_clock::now() + milliseconds(500), lost));
  EXPECT_EQ(s.cycle(), 10u);
  EXPECT_FALSE(lost);
}

TEST(LockstepInput, IsLostAfterAWholeWaitThenOnlyPolledWhileSilent) {
  ScriptedReader<Sample> reader;
  Sample s;
  bool lost = false;
  EXPECT_FALSE(take_lockstep_input(reader, s, 3, steady_clock::now() + milliseconds(20), lost));
  EXPECT_TRUE(lost);
  // Silent: a poll, not another wait.
  const int waits_before = reader.waits();
  EXPECT_FALSE(take_lockstep_input(reader, s, 4, steady_clock::now() + milliseconds(2000), lost));
  EXPECT_EQ(reader.waits(), waits_before);
  EXPECT_TRUE(lost);
}

// The race of symptom 1: after one loss, every later sample came an instant
// after the poll, and the controller computed with the previous one (the
// estimate of k - 2, the Reference carried forward) for as long as the race
// went that way. Heard again, the publisher is waited for at once.
TEST(LockstepInput, APublisherHeardAgainIsWaitedForNotPolledPast) {
  ScriptedReader<Sample> reader;
  Sample s = at(6);
  bool lost = true;
  reader.in_flight(at(7));  // back: its first sample since the loss is on its way
  for (std::uint64_t k = 8; k < 40; ++k) {
    reader.land();  // the sample of k - 1 came late
    reader.in_flight(at(k));
    const bool exact =
        take_lockstep_input(reader, s, k, steady_clock::now() + milliseconds(500), lost);
    EXPECT_TRUE(exact) << "cycle " << k << " computed with the sample of " << s.cycle();
    EXPECT_EQ(s.cycle(), k);
    EXPECT_FALSE(lost);
  }
}

TEST(LockstepInput, ALaterSampleMeansBehindNotLost) {
  ScriptedReader<Sample> reader;
  reader.arrived(at(12));
  Sample s;
  bool lost = true;
  EXPECT_FALSE(take_lockstep_input(reader, s, 10, steady_clock::now() + milliseconds(500), lost));
  EXPECT_EQ(s.cycle(), 12u);
  EXPECT_FALSE(lost);
}

// Symptom 3: the killed fallback, restarted, answers every cycle, but its
// output of k always reaches the supervisor just after the supervisor polled
// for it (it is only polled once silent for the watchdog's N periods). It
// was never present again: "no fallback_available again after the restart".
TEST(CollectOutput, ASilentControllerHeardAgainIsTakenBack) {
  constexpr int kWatchdog = 5;
  ScriptedReader<servo::ControllerOutput> reader;
  OutputSlot slot;
  slot.silent = kWatchdog + 100;  // long dead
  int present = 0;
  for (std::uint64_t k = 2000; k < 2050; ++k) {
    reader.land();
    reader.in_flight(output_of(k));
    if (collect_output(reader, slot, k, steady_clock::now() + milliseconds(500), true, kWatchdog))
      ++present;
  }
  // Silent at the first cycle (nothing from it has arrived yet: a poll);
  // heard at the second (its output of the first came late), so waited for
  // and present from then on. Only polled, it was present at none.
  EXPECT_EQ(present, 49);
  EXPECT_EQ(slot.silent, 0);
}

TEST(CollectOutput, ASilentControllerNeverHeardCostsNoWait) {
  ScriptedReader<servo::ControllerOutput> reader;
  OutputSlot slot;
  slot.silent = 5;
  const auto start = steady_clock::now();
  EXPECT_FALSE(
      collect_output(reader, slot, 100, steady_clock::now() + milliseconds(2000), true, 5));
  EXPECT_LT(steady_clock::now() - start, milliseconds(500));
  EXPECT_EQ(slot.silent, 6);
}

TEST(CollectOutput, AnOutputAheadIsKeptForItsCycle) {
  ScriptedReader<servo::ControllerOutput> reader;
  OutputSlot slot;
  reader.arrived(output_of(11));
  EXPECT_FALSE(collect_output(reader, slot, 10, steady_clock::now() + milliseconds(50), true, 5));
  EXPECT_EQ(slot.ahead.cycle, 11u);
  EXPECT_TRUE(collect_output(reader, slot, 11, steady_clock::now() + milliseconds(50), true, 5));
  EXPECT_EQ(slot.latest.cycle, 11u);
}

// A controller killed and restarted faster than the watchdog's N periods:
// its outputs come back from a new writer, and the slot says so until the
// supervisor clears it (the core then hands over to the fallback). The old
// writer's outputs before the kill never count as a restart.
TEST(CollectOutput, AnOutputFromANewWriterMarksTheControllerRestarted) {
  ScriptedReader<servo::ControllerOutput> reader;
  OutputSlot slot;
  for (std::uint64_t k = 0; k < 3; ++k) {
    reader.arrived(output_of(k));
    EXPECT_TRUE(collect_output(reader, slot, k, steady_clock::now() + milliseconds(50), true, 5));
    EXPECT_FALSE(slot.restarted) << "cycle " << k;
  }
  EXPECT_FALSE(collect_output(reader, slot, 3, steady_clock::now() + milliseconds(20), true, 5));
  EXPECT_FALSE(slot.restarted);
  reader.replace_writer();
  reader.arrived(output_of(4));
  EXPECT_TRUE(collect_output(reader, slot, 4, steady_clock::now() + milliseconds(50), true, 5));
  EXPECT_TRUE(slot.restarted);
  slot.restarted = false;  // the supervisor's step had it
  reader.arrived(output_of(5));
  EXPECT_TRUE(collect_output(reader, slot, 5, steady_clock::now() + milliseconds(50), true, 5));
  EXPECT_FALSE(slot.restarted);
}

}  // namespace
}  // namespace servo::service
