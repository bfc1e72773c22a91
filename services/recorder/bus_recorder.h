// The DDS side of servo-recorder: one reader a servo topic, every received sample handed to a
// wire::TraceSession (its wire CDR) with its log and publish time:
//   lockstep   log = publish = the sample's own time_s (simulated time, from 0); OperatorCommand,
//              which has none, the time_s of the latest RigState;
//   real time  log = the wall clock at the release of the sample's cycle: the source timestamp
//              of that cycle's RigState (Fast DDS stamps a sample with its writer's
//              CLOCK_REALTIME at write(); the rig writes RigState(k) as cycle k is released),
//              the same for every topic of the cycle. A cycle whose RigState did not arrive (yet:
//              Reference(k + 1) goes out before RigState(k + 1)) is placed from the latest
//              RigState by the difference of their time_s. publish = the sample's own source
//              timestamp. A sample without a source timestamp, and any before the first
//              RigState, takes its reception time (the DDS reader's, on this host's wall clock);
//              OperatorCommand, of no cycle, its own source timestamp for both.
//
//   dds::Participant participant(options);
//   BusRecorder bus(participant, system.mode, {"dsftsc_feso", "pid"}, session);
//   while (!stop) { sleep(kPollPeriod); bus.drain(); }
//   bus.drain();                                     // what arrived before the stop
//
// The DDS listeners only count arrivals (dds::ReaderEndpoint; nobody waits on them, so they never
// wake a thread); taking, encoding and queueing happen on the caller's thread, a batch every few
// milliseconds, and TraceRecorder::record never blocks, so a slow disk never reaches the DDS
// receive threads. Every reader is keep-last and deep (1000 samples: a second of the 1 kHz bus)
// so the recording thread may lag without losing samples.
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "dds/participant.h"
#include "dds/reader.h"
#include "idl/ControllerOutput.h"
#include "idl/DisturbanceEstimate.h"
#include "idl/DriveCommand.h"
#include "idl/OperatorCommand.h"
#include "idl/Reference.h"
#include "idl/RigState.h"
#include "idl/SupervisorStatus.h"
#include "service/system_config.h"
#include "wire/trace_session.h"

namespace servo::recorder {

inline constexpr int kReaderDepth = 1000;
// How often the recording thread takes what has arrived: batches, not a wake-up per sample.
inline constexpr std::chrono::milliseconds kPollPeriod{5};

struct BusCounters {
  std::uint64_t received = 0;  // samples taken from the readers
  std::uint64_t recorded = 0;  // accepted by TraceRecorder::record
  std::uint64_t refused = 0;   // not recorded: did not encode, unknown id, or dropped
  // Cycles skipped between two consecutive samples of a per-cycle topic: lost on the bus before
  // they reached the recorder (best-effort delivery, or a reader that fell behind).
  std::uint64_t missed_cycles = 0;
  // Samples whose cycle did not follow the previous one's (a repeat, or a restarted rig).
  std::uint64_t out_of_order = 0;
};

class BusRecorder {
 public:
  // Creates the readers (throws dds::DdsError). `session` must have a channel for every id.
  // `log_name` begins the warnings it logs (gaps, a late start). A late start is a warning for
  // a recording (its trace misses the run's beginning) and only news for a live view, which
  // joins running systems as a matter of course (kInfo).
  enum class LateStart { kWarn, kInfo };
  BusRecorder(dds::Participant& participant, service::SystemConfig::Mode mode,
              const std::vector<std::string>& controllers, wire::TraceSession& session,
              std::string log_name = "servo-recorder", LateStart late_start = LateStart::kWarn);
  ~BusRecorder();
  BusRecorder(const BusRecorder&) = delete;
  BusRecorder& operator=(const BusRecorder&) = delete;

  // Records everything received so far on every topic; returns the samples taken.
  std::size_t drain();

  // True once every per-cycle topic (all but OperatorCommand) has a matched writer.
  bool matched() const;
  // The per-cycle topics without a matched writer.
  std::vector<std::string> unmatched() const;
  // The last cycle recorded on every one of RigState, DisturbanceEstimate, Reference,
  // DriveCommand and SupervisorStatus; -1 until each has one.
  long long complete_cycle() const;
  const BusCounters& counters() const { return counters_; }
  // "servo.recorder" metadata: for each topic its first and last cycle, samples and missed
  // cycles, and the totals.
  trace::KeyValueMap report() const;

 private:
  template <class T>
  struct Topic;
  template <class T>
  std::size_t drain_topic(Topic<T>& topic);
  template <class T>
  void record(Topic<T>& topic, const T& sample, wire::Stamp stamp);
  // Takes the oldest unread sample into topic.sample with its SampleInfo.
  template <class T>
  static bool take(Topic<T>& topic);
  // Real time: the stamp of a sample of `cycle` at `time_s`, its own wall clock `own_ns`.
  wire::Stamp release_stamp(unsigned long long cycle, double time_s, std::uint64_t own_ns) const;

  wire::TraceSession& session_;
  std::string log_name_;
  LateStart late_start_;
  std::unique_ptr<Topic<RigState>> rig_;
  std::unique_ptr<Topic<DisturbanceEstimate>> estimate_;
  std::unique_ptr<Topic<Reference>> reference_;
  std::unique_ptr<Topic<DriveCommand>> command_;
  std::unique_ptr<Topic<SupervisorStatus>> status_;
  std::unique_ptr<Topic<OperatorCommand>> operator_;
  std::vector<std::unique_ptr<Topic<ControllerOutput>>> outputs_;
  // The simulated time of the latest RigState: the log time of OperatorCommand, which has none.
  std::uint64_t now_ns_ = 0;
  // Real time: each recent cycle's release on the wall clock (its RigState's source timestamp),
  // by cycle modulo the size, and the latest.
  struct Release {
    unsigned long long cycle = 0;
    double time_s = 0.0;
    std::uint64_t wall_ns = 0;
    bool known = false;
  };
  bool wall_clock_;
  std::vector<Release> releases_;
  Release latest_;
  BusCounters counters_;
};

}  // namespace servo::recorder
