#include "recorder/bus_recorder.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <type_traits>
#include <utility>

#include "dds/topics.h"
#include "service/bus_qos.h"

namespace servo::recorder {

template <class T>
struct BusRecorder::Topic {
  Topic(dds::Participant& participant, std::string topic_name, const dds::EndpointQos& qos,
        bool per_cycle)
      : name(std::move(topic_name)), reader(participant, name, qos), required(per_cycle) {}

  std::string name;
  dds::Reader<T> reader;
  // Preallocated: taking allocates nothing for the bounded types.
  T sample;
  eprosima::fastdds::dds::SampleInfo info;
  bool required;
  long long first_cycle = -1;
  long long last_cycle = -1;
  std::uint64_t samples = 0;
  std::uint64_t missed = 0;
  std::uint64_t gaps_logged = 0;
};

namespace {

template <class T>
unsigned long long cycle_of(const T& sample) {
  return sample.cycle();
}
template <>
unsigned long long cycle_of(const OperatorCommand& sample) {
  return sample.sequence();
}

std::uint64_t ns_of(const eprosima::fastrtps::rtps::Time_t& t) {
  if (t.seconds() <= 0) return 0;  // unset (0) or invalid (-1)
  const std::int64_t ns = t.to_ns();
  return ns > 0 ? static_cast<std::uint64_t>(ns) : 0;
}

// The sample's own wall clock: its writer's source timestamp, else its reception here, else now.
std::uint64_t own_wall_clock(const eprosima::fastdds::dds::SampleInfo& info) {
  if (const std::uint64_t source = ns_of(info.source_timestamp)) return source;
  if (const std::uint64_t received = ns_of(info.reception_timestamp)) return received;
  return wire::wall_clock_now_ns();
}

// A cycle's release kept as long as the readers' history: a cycle's other topics arrive within it.
constexpr std::size_t kReleases = 1024;

}  // namespace

BusRecorder::BusRecorder(dds::Participant& participant, service::SystemConfig::Mode mode,
                         const std::vector<std::string>& controllers, wire::TraceSession& session,
                         std::string log_name, LateStart late_start)
    : session_(session),
      log_name_(std::move(log_name)),
      late_start_(late_start),
      wall_clock_(mode != service::SystemConfig::Mode::kLockstep),
      releases_(wall_clock_ ? kReleases : 0) {
  const dds::EndpointQos qos = service::bus_qos(mode, kReaderDepth);
  rig_ = std::make_unique<Topic<RigState>>(participant, dds::topics::kRigState, qos, true);
  estimate_ = std::make_unique<Topic<DisturbanceEstimate>>(
      participant, dds::topics::kDisturbanceEstimate, qos, true);
  reference_ = std::make_unique<Topic<Reference>>(participant, dds::topics::kReference, qos, true);
  command_ =
      std::make_unique<Topic<DriveCommand>>(participant, dds::topics::kDriveCommand, qos, true);
  status_ = std::make_unique<Topic<SupervisorStatus>>(participant, dds::topics::kSupervisorStatus,
                                                      qos, true);
  // Operator commands are rare and may have no writer at all (no servoctl running).
  operator_ = std::make_unique<Topic<OperatorCommand>>(participant, dds::topics::kOperatorCommand,
                                                       qos, false);
  for (const std::string& id : controllers) {
    outputs_.push_back(std::make_unique<Topic<ControllerOutput>>(
        participant, dds::topics::controller_output(id), qos, true));
  }
}

BusRecorder::~BusRecorder() = default;

// Gaps are logged, a few a topic; all of them are counted.
constexpr std::uint64_t kGapsLogged = 5;

template <class T>
bool BusRecorder::take(Topic<T>& topic) {
  using eprosima::fastrtps::types::ReturnCode_t;
  // Dispose/unregister notifications carry no data.
  while (topic.reader.native().take_next_sample(&topic.sample, &topic.info) ==
         ReturnCode_t::RETCODE_OK) {
    if (topic.info.valid_data) return true;
  }
  return false;
}

wire::Stamp BusRecorder::release_stamp(unsigned long long cycle, double time_s,
                                       std::uint64_t own_ns) const {
  if (!latest_.known) return {own_ns, own_ns};
  // A cycle past the latest RigState is a previous run's (a restarted rig counts from 0 again).
  const Release& exact = releases_[cycle % releases_.size()];
  if (exact.known && exact.cycle == cycle && cycle <= latest_.cycle) return {exact.wall_ns, own_ns};
  const double ns = static_cast<double>(latest_.wall_ns) + (time_s - latest_.time_s) * 1e9;
  return {ns > 0.0 ? static_cast<std::uint64_t>(std::llround(ns)) : 0, own_ns};
}

template <class T>
void BusRecorder::record(Topic<T>& topic, const T& sample, wire::Stamp stamp) {
  ++counters_.received;
  ++topic.samples;
  const auto cycle = static_cast<long long>(cycle_of(sample));
  if (topic.first_cycle < 0) {
    topic.first_cycle = cycle;
    if (topic.required && cycle > 0)
      spdlog::log(late_start_ == LateStart::kWarn ? spdlog::level::warn : spdlog::level::info,
                  "{}: {} starts at cycle {}", log_name_, topic.name, cycle);
  } else if (topic.required && cycle > topic.last_cycle + 1) {
    const auto missed = static_cast<std::uint64_t>(cycle - topic.last_cycle - 1);
    topic.missed += missed;
    counters_.missed_cycles += missed;
    if (topic.gaps_logged++ < kGapsLogged)
      spdlog::warn("{}: {}: cycles {}..{} never arrived", log_name_, topic.name,
                   topic.last_cycle + 1, cycle - 1);
  } else if (topic.required && cycle <= topic.last_cycle) {
    ++counters_.out_of_order;
  }
  topic.last_cycle = cycle;
  if (session_.record(sample, stamp)) {
    ++counters_.recorded;
  } else {
    ++counters_.refused;
  }
}

template <class T>
std::size_t BusRecorder::drain_topic(Topic<T>& topic) {
  std::size_t taken = 0;
  while (take(topic)) {
    ++taken;
    if constexpr (std::is_same_v<T, OperatorCommand>) {
      if (wall_clock_) {
        const std::uint64_t own = own_wall_clock(topic.info);
        record(topic, topic.sample, wire::Stamp{own, own});
      } else {
        record(topic, topic.sample, wire::Stamp{now_ns_, now_ns_});
      }
    } else if (wall_clock_) {
      record(
          topic, topic.sample,
          release_stamp(topic.sample.cycle(), topic.sample.time_s(), own_wall_clock(topic.info)));
    } else {
      const std::uint64_t t = wire::to_nanoseconds(topic.sample.time_s());
      record(topic, topic.sample, wire::Stamp{t, t});
    }
  }
  return taken;
}

std::size_t BusRecorder::drain() {
  std::size_t taken = 0;
  // RigState first: it is the clock every other topic is stamped with.
  while (take(*rig_)) {
    ++taken;
    const RigState& state = rig_->sample;
    now_ns_ = wire::to_nanoseconds(state.time_s());
    if (wall_clock_) {
      const std::uint64_t release = own_wall_clock(rig_->info);
      latest_ = Release{state.cycle(), state.time_s(), release, true};
      releases_[state.cycle() % releases_.size()] = latest_;
      record(*rig_, state, wire::Stamp{release, release});
    } else {
      record(*rig_, state, wire::Stamp{now_ns_, now_ns_});
    }
  }
  taken += drain_topic(*estimate_);
  taken += drain_topic(*reference_);
  for (auto& output : outputs_) taken += drain_topic(*output);
  taken += drain_topic(*command_);
  taken += drain_topic(*status_);
  taken += drain_topic(*operator_);
  return taken;
}

std::vector<std::string> BusRecorder::unmatched() const {
  std::vector<std::string> names;
  auto check = [&](const auto& topic) {
    if (topic.required && topic.reader.matched_writers() < 1) names.push_back(topic.name);
  };
  check(*rig_);
  check(*estimate_);
  check(*reference_);
  for (const auto& output : outputs_) check(*output);
  check(*command_);
  check(*status_);
  return names;
}

trace::KeyValueMap BusRecorder::report() const {
  trace::KeyValueMap report;
  auto add = [&](const auto& topic) {
    const std::string key = "topic:" + topic.name + ":";
    report[key + "samples"] = std::to_string(topic.samples);
    report[key + "first_cycle"] = std::to_string(topic.first_cycle);
    report[key + "last_cycle"] = std::to_string(topic.last_cycle);
    report[key + "missed_cycles"] = std::to_string(topic.missed);
  };
  add(*rig_);
  add(*estimate_);
  add(*reference_);
  for (const auto& output : outputs_) add(*output);
  add(*command_);
  add(*status_);
  add(*operator_);
  report["received"] = std::to_string(counters_.received);
  report["recorded"] = std::to_string(counters_.recorded);
  report["refused"] = std::to_string(counters_.refused);
  report["missed_cycles"] = std::to_string(counters_.missed_cycles);
  report["out_of_order"] = std::to_string(counters_.out_of_order);
  return report;
}

bool BusRecorder::matched() const { return unmatched().empty(); }

long long BusRecorder::complete_cycle() const {
  return std::min({rig_->last_cycle, estimate_->last_cycle, reference_->last_cycle,
                   command_->last_cycle, status_->last_cycle});
}

}  // namespace servo::recorder
