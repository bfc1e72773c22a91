#include "node_run.h"

#include <spdlog/spdlog.h>

#include <chrono>

#include "dds/topics.h"
#include "runtime/latency_statistics.h"
#include "runtime/monotonic_clock.h"
#include "runtime/periodic_loop.h"
#include "runtime/realtime.h"
#include "runtime/stop_signals.h"
#include "service/bus_qos.h"
#include "wire/component_conversions.h"

namespace servo::node {

using namespace std::chrono;

namespace {

// What one cycle can record: RigState, Reference, DisturbanceEstimate,
// DriveCommand, SupervisorStatus and one ControllerOutput a controller
// (NodePublisher).
constexpr std::size_t kTraceRoomForACycle = 5 + supervision::kMaxControllers;

bool is_lockstep(const service::SystemConfig& system) {
  return system.mode == service::SystemConfig::Mode::kLockstep;
}

// Lockstep delivers every sample (reliable, paced by acknowledgements);
// real time is best effort like the services.
dds::EndpointQos topic_qos(const service::SystemConfig& system) {
  dds::EndpointQos qos = service::bus_qos(system.mode, is_lockstep(system) ? 64 : 8);
  qos.heartbeat_period = milliseconds(1);
  return qos;
}

std::unique_ptr<NodeTrace> open_trace(const service::ServiceArgs& args,
                                      const NodeConfiguration& c) {
  if (args.trace.empty()) return nullptr;
  return std::make_unique<NodeTrace>(args.trace, c.system, c.experiment);
}

// The cycle as main.cpp's services would run it: every component of the
// system, with the rig given.
components::NodeCycle make_cycle(const NodeConfiguration& c, components::Rig& rig) {
  const experiment::ExperimentConfig& e = c.experiment;
  std::vector<components::ControllerComponent> controllers;
  for (size_t i = 0; i < c.controllers.size(); ++i)
    controllers.emplace_back(c.controllers[i], e.base_period, c.controller_services[i].fault);
  return components::NodeCycle(
      rig, components::ObserverComponent(e.observer, e.base_period, c.observer.gap_reset_periods),
      std::move(controllers),
      components::SupervisorComponent(c.supervisor_core, e.reference, e.base_period),
      e.observer.compensation_delay_cycles);
}

}  // namespace

NodeRun::NodeRun(const char* program, const service::ServiceArgs& args, const NodeConfiguration& c,
                 components::Rig& rig)
    : program_(program),
      args_(args),
      c_(c),
      rig_(rig),
      lockstep_(is_lockstep(c.system)),
      cycles_(c.experiment.cycles()),
      trace_(open_trace(args, c)),
      process_(c.system, "node", "node"),
      publisher_(process_.participant(), c.system, topic_qos(c.system)),
      operator_reader_(process_.participant(), dds::topics::kOperatorCommand,
                       service::bus_qos(c.system.mode)),
      roster_(process_.participant()),
      cycle_(make_cycle(c, rig)),
      log_(program, cycle_.supervisor().core()),
      stop_on_exit_(c.supervisor_core) {
  if (trace_) publisher_.set_trace(&trace_->session());
  for (const auto& name : c.system.service_names())
    hosted_.push_back(std::make_unique<service::Heartbeat>(process_.participant(), name));
  for (auto& h : hosted_) h->set_ready(true);
  process_.heartbeat().set_ready(true);
}

int NodeRun::run() {
  if (!wait_for_service()) return 1;
  publisher_thread_ = std::thread([this] { publish_records(); });
  spdlog::info("{}: {} cycles of {} s, {} mode, {} controllers", program_, cycles_,
               c_.experiment.base_period, lockstep_ ? "lockstep" : "real-time",
               c_.system.controllers.size());
  process_.enter_loop();
  if (lockstep_)
    run_lockstep();
  else
    run_real_time();
  release_and_drain();
  return finish();
}

bool NodeRun::wait_for_service() {
  if (args_.wait_for.empty()) return true;
  std::vector<std::string> missing;
  if (roster_.wait_ready({args_.wait_for}, process_.startup_timeout(), &missing)) return true;
  spdlog::error("{}: {} not ready within {} s", program_, args_.wait_for,
                c_.system.startup_timeout);
  return false;
}

void NodeRun::publish_records() {
  // Below every control thread; above the machine's normal load when the
  // system names a watcher priority.
  if (!lockstep_ && c_.system.watcher_priority > 0) {
    runtime::RealtimeOptions o;
    o.fifo_priority = c_.system.watcher_priority;
    o.lock_memory = false;
    runtime::make_current_thread_realtime(o);
  } else {
    runtime::make_current_thread_normal();
  }
  components::NodeCycleRecord r;
  OperatorCommand op;
  unsigned long published = 0;
  unsigned long long last_cycle = 0;
  while (true) {
    bool any = false;
    while (records_.try_pop(r)) {
      any = true;
      // Lockstep's trace is complete: its writer thread, not the machine's
      // load, sets the pace (one cycle records a dozen samples; a loaded
      // run dropped 1846 of 10616).
      while (lockstep_ && trace_ && trace_->room() < kTraceRoomForACycle)
        std::this_thread::sleep_for(microseconds(100));
      publisher_.publish(r);
      log_.decision(r.events, r.status.snapshot, r.rig.cycle);
      last_cycle = r.rig.cycle;
      ++published;
      // Pace lockstep by the readers: never more unacknowledged samples
      // than the history holds.
      if (lockstep_ && published % 32 == 0) publisher_.wait_acknowledged(seconds(5));
      for (auto& h : hosted_) h->set_cycle(last_cycle);
      process_.heartbeat().set_cycle(last_cycle);
    }
    while (operator_reader_.take(op)) {
      log_.operator_command(op, last_cycle);
      OperatorMail mail;
      mail.action = wire::from_idl(op.action());
      mail.controller = supervision::ControllerId(
          std::string_view(op.controller_id().c_str(), op.controller_id().size()));
      if (!mailbox_.try_push(mail))
        spdlog::warn("{}: operator command dropped: mailbox full", program_);
    }
    if (!any) {
      if (control_done_.load(std::memory_order_acquire) && records_.size() == 0) break;
      std::this_thread::sleep_for(microseconds(200));
    }
  }
  if (lockstep_) publisher_.wait_acknowledged(seconds(5));
}

supervision::OperatorRequest NodeRun::operator_request() {
  supervision::OperatorRequest request;
  if (mailbox_.try_pop(mail_)) {
    requested_ = mail_.controller;
    request.action = mail_.action;
    request.controller_id = requested_.view();
  }
  return stop_on_exit_.request(runtime::stop_requested(), request);
}

void NodeRun::run_lockstep() {
  while (static_cast<long>(cycle_.next_cycle()) < cycles_) {
    const components::NodeCycleRecord& r = cycle_.step(operator_request());
    // Every cycle reaches the topics in lockstep: wait for room; after
    // SIGTERM (the stop's cycles) at most 100 ms, in case nobody drains.
    const auto give_up = steady_clock::now() + milliseconds(100);
    while (!records_.try_push(r) && (!runtime::stop_requested() || steady_clock::now() < give_up))
      std::this_thread::sleep_for(microseconds(50));
    if (!stop_on_exit_.keep_running(runtime::stop_requested(), r)) break;
  }
}

void NodeRun::run_real_time() {
  unsigned long misses = 0;
  runtime::LatencyStatistics latency(static_cast<std::size_t>(std::max<long>(cycles_, 1)));
  runtime::PeriodicLoop::Options lo;
  lo.period = duration_cast<nanoseconds>(duration<double>(c_.experiment.base_period));
  runtime::PeriodicLoop loop(lo);
  const nanoseconds deadline = lo.period * 9 / 10;
  // The loop ends by its step's word: after SIGTERM, once the stop is done.
  const std::atomic<bool> never{false};
  loop.run(never, [&](const runtime::CycleTiming& timing) {
    const components::NodeCycleRecord& r = cycle_.step(operator_request());
    const nanoseconds done = runtime::monotonic_now() - timing.release;
    latency.record(done);
    // The same criterion as the rig over DDS: a command later than 0.9 of
    // the period missed its release.
    if (done > deadline) ++misses;
    cycle_.set_timing(static_cast<std::uint32_t>(misses), runtime::to_microseconds(done));
    if (!records_.try_push(r)) dropped_.fetch_add(1, std::memory_order_relaxed);
    if (!stop_on_exit_.keep_running(runtime::stop_requested(), r)) return false;
    return c_.system.run_until_stopped || static_cast<long>(cycle_.next_cycle()) < cycles_;
  });
  const auto s = latency.summary();
  spdlog::info(
      "{}: {} deadline misses in {} cycles, {} loop overruns; release-to-command latency "
      "min {:.1f} median {:.1f} p99 {:.1f} p99.9 {:.1f} max {:.1f} us",
      program_, misses, loop.cycles(), loop.deadline_misses(), runtime::to_microseconds(s.min),
      runtime::to_microseconds(s.median), runtime::to_microseconds(s.p99),
      runtime::to_microseconds(s.p999), runtime::to_microseconds(s.max));
}

void NodeRun::release_and_drain() {
  runtime::make_current_thread_normal();
  // The drive let go of while it is still commanded: after the stop above
  // and before the publisher's and the trace's ends take their time (a CAN
  // drive's RPDO deadline would otherwise fault it meanwhile).
  rig_.release();
  control_done_.store(true, std::memory_order_release);
  publisher_thread_.join();
}

int NodeRun::finish() {
  if (stop_on_exit_.stopping())
    spdlog::info("{}: stopped on request: {} cycles to the drive disabled (bound {}), {}", program_,
                 stop_on_exit_.cycles_used(), stop_on_exit_.bound_cycles(),
                 supervision::to_string(cycle_.last().status.snapshot.state));
  spdlog::info("{}: finished at cycle {}; {} cycles dropped from the topics", program_,
               cycle_.next_cycle() == 0 ? 0 : cycle_.next_cycle() - 1, dropped_.load());
  if (trace_) {
    std::string error;
    if (!trace_->close(&error)) {
      spdlog::error("{}: trace: {}", program_, error);
      return 1;
    }
    // After close: it writes what was still queued.
    const trace::TraceCounters t = trace_->counters();
    spdlog::info("{}: trace {}: {} samples written, {} dropped; writer thread CPU {:.3f} s",
                 program_, args_.trace, t.written, t.dropped_total(),
                 static_cast<double>(t.writer_cpu_ns) * 1e-9);
  }
  for (auto& h : hosted_) h->set_detail("done");
  process_.heartbeat().set_detail("done");
  for (auto& h : hosted_) h->publish_now();
  process_.heartbeat().publish_now();
  std::this_thread::sleep_for(milliseconds(100));
  return 0;
}

}  // namespace servo::node
