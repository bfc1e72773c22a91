#include "supervision/supervisor_core.h"

#include <cmath>
#include <cstdio>
#include <cstring>

namespace servo::supervision {
namespace {

int index_of(const std::array<ControllerId, kMaxControllers>& ids, int count, std::string_view id) {
  for (int i = 0; i < count; ++i)
    if (ids[static_cast<std::size_t>(i)] == id) return i;
  return -1;
}

// Lets the constructor refuse a config before any member is built from it.
const SupervisorConfig& validated(const SupervisorConfig& config) {
  validate(config);
  return config;
}

}  // namespace

SupervisorCore::SupervisorCore(const SupervisorConfig& config)
    : limits_(validated(config).limits),
      period_(config.period),
      overspeed_trip_time_(config.overspeed_trip_time),
      watchdog_periods_(config.watchdog_periods),
      reject_current_(config.reject_current),
      reject_speed_(config.effective_reject_speed()),
      limiter_(config.limits) {
  controller_count_ = static_cast<int>(config.controllers.size());
  for (int i = 0; i < controller_count_; ++i)
    ids_[static_cast<std::size_t>(i)] =
        ControllerId(config.controllers[static_cast<std::size_t>(i)]);
  active_ = controller_index(config.initial_controller);
  fallback_ =
      config.fallback_controller.empty() ? -1 : controller_index(config.fallback_controller);
  for (const ScriptedSwitch& s : config.scripted_switches) {
    const int controller = controller_index(s.controller);
    if (s.cycle == 0) {
      active_ = controller;  // nothing to switch from at the first cycle
      continue;
    }
    script_[static_cast<std::size_t>(script_count_++)] = ScriptEntry{s.cycle, controller};
  }
  if (config.auto_run) enter_running();
  update_status(0);
}

const ControllerId& SupervisorCore::controller_id(int index) const {
  return ids_[static_cast<std::size_t>(index)];
}

int SupervisorCore::controller_index(std::string_view id) const {
  return index_of(ids_, controller_count_, id);
}

SupervisorCore::Verdict SupervisorCore::judge(const ControllerSampleInput& s,
                                              unsigned long long cycle) const {
  if (!s.present || s.cycle != cycle) return Verdict::kMissing;
  if (!s.valid || !std::isfinite(s.current_command) || !std::isfinite(s.speed_command) ||
      std::fabs(s.current_command) > reject_current_ || std::fabs(s.speed_command) > reject_speed_)
    return Verdict::kRejected;
  return Verdict::kUsable;
}

SupervisorDecision SupervisorCore::step(const SupervisorInputs& in) {
  SupervisorDecision d;
  // What the previous step scheduled takes effect at this boundary.
  if (pending_controller_ >= 0) {
    active_ = pending_controller_;
    pending_controller_ = -1;
    controller_bad_periods_ = 0;
    controller_bad_rejected_ = false;
  }
  if (start_pending_) {
    start_pending_ = false;
    if (state_ == SupervisorState::kArmed) enter_running();
  }

  Verdict rig = Verdict::kMissing;
  if (in.rig.present && in.rig.cycle == in.cycle)
    rig = std::isfinite(in.rig.motor_speed) ? Verdict::kUsable : Verdict::kRejected;
  if (rig == Verdict::kUsable) last_motor_speed_ = in.rig.motor_speed;

  int requested_switch = -1;
  d.operator_outcome = apply_request(in, rig, requested_switch);
  const bool start_requested = start_pending_;

  d.active_controller = active_;
  int watchdog_switch = -1;
  double current = 0.0;
  if (state_ == SupervisorState::kRunning) {
    const SupervisorState before = state_;
    current = run_cycle(in, rig, watchdog_switch);
    d.fault_entered = before != state_;
    last_applied_current_ = current;
  }
  d.current = current;
  d.last_applied_current = current;
  d.enable = state_ == SupervisorState::kArmed || state_ == SupervisorState::kRunning;
  schedule_next(in.cycle, requested_switch, watchdog_switch, start_requested, d);
  update_status(in.cycle);
  d.status = status_;
  return d;
}

OperatorOutcome SupervisorCore::apply_request(const SupervisorInputs& in, Verdict rig,
                                              int& requested_switch) {
  switch (in.request.action) {
    case OperatorAction::kNone:
      return OperatorOutcome::kNone;
    case OperatorAction::kArm:
      if (state_ != SupervisorState::kIdle) return OperatorOutcome::kRefusedInThisState;
      state_ = SupervisorState::kArmed;
      return OperatorOutcome::kAccepted;
    case OperatorAction::kStart:
      if (state_ != SupervisorState::kArmed) return OperatorOutcome::kRefusedInThisState;
      start_pending_ = true;
      return OperatorOutcome::kAccepted;
    case OperatorAction::kDisarm:
      if (state_ == SupervisorState::kFault) return OperatorOutcome::kRefusedInThisState;
      state_ = SupervisorState::kIdle;
      start_pending_ = false;
      return OperatorOutcome::kAccepted;
    case OperatorAction::kResetFault:
      if (state_ != SupervisorState::kFault) return OperatorOutcome::kRefusedInThisState;
      if (!fault_cause_cleared(in, rig)) return OperatorOutcome::kRefusedCauseActive;
      state_ = SupervisorState::kIdle;
      fault_cause_ = FaultCause::kNone;
      fault_reason_[0] = '\0';
      return OperatorOutcome::kAccepted;
    case OperatorAction::kSwitchController: {
      const int index = controller_index(in.request.controller_id);
      if (index < 0) return OperatorOutcome::kUnknownController;
      requested_switch = index;
      return OperatorOutcome::kAccepted;
    }
  }
  return OperatorOutcome::kRefusedInThisState;
}

bool SupervisorCore::fault_cause_cleared(const SupervisorInputs& in, Verdict rig) const {
  // Nothing can be judged without a current rig sample.
  if (rig != Verdict::kUsable) return false;
  switch (fault_cause_) {
    case FaultCause::kOverspeed:
      return std::fabs(in.rig.motor_speed) <= limits_.speed_limit;
    case FaultCause::kControllerWatchdog:
      return judge(in.controllers[static_cast<std::size_t>(active_)], in.cycle) == Verdict::kUsable;
    case FaultCause::kRigWatchdog:
    case FaultCause::kNone:
      return true;
  }
  return true;
}

double SupervisorCore::run_cycle(const SupervisorInputs& in, Verdict rig, int& watchdog_switch) {
  if (rig == Verdict::kUsable) {
    rig_bad_periods_ = 0;
    rig_bad_rejected_ = false;
  } else {
    ++rig_bad_periods_;
    if (rig == Verdict::kRejected) {
      ++rejected_samples_;
      rig_bad_rejected_ = true;
    }
    if (rig_bad_periods_ >= watchdog_periods_) {
      ++watchdog_events_;
      std::snprintf(fault_reason_, sizeof fault_reason_, "rig sample %s for %d periods",
                    rig_bad_rejected_ ? "missing or invalid" : "missing", rig_bad_periods_);
      enter_fault(FaultCause::kRigWatchdog);
      return 0.0;
    }
  }

  const ControllerSampleInput& sample = in.controllers[static_cast<std::size_t>(active_)];
  double command = 0.0;
  switch (judge(sample, in.cycle)) {
    case Verdict::kUsable:
      controller_bad_periods_ = 0;
      controller_bad_rejected_ = false;
      command = sample.current_command;
      if (std::fabs(sample.speed_command) > limits_.speed_limit) ++speed_command_hits_;
      break;
    case Verdict::kMissing:
      ++controller_bad_periods_;
      command = last_applied_current_;  // hold through jitter
      break;
    case Verdict::kRejected:
      ++controller_bad_periods_;
      ++rejected_samples_;
      controller_bad_rejected_ = true;
      command = 0.0;  // never apply garbage
      break;
  }
  if (controller_bad_periods_ >= watchdog_periods_) {
    command = watchdog_event(in, watchdog_switch);
    if (state_ == SupervisorState::kFault) return 0.0;
  }

  // Without a trustworthy speed the limiter cannot act: no current.
  if (rig == Verdict::kRejected) return 0.0;
  const double current = limiter_.limit(command, last_motor_speed_, period_);
  if (limiter_.overspeed_time() > overspeed_trip_time_) {
    std::snprintf(fault_reason_, sizeof fault_reason_,
                  "overspeed: |w_m| %.1f rad/s above %.1f rad/s for %.2f s",
                  std::fabs(last_motor_speed_), limits_.speed_limit, limiter_.overspeed_time());
    enter_fault(FaultCause::kOverspeed);
    return 0.0;
  }
  return current;
}

double SupervisorCore::watchdog_event(const SupervisorInputs& in, int& watchdog_switch) {
  ++watchdog_events_;
  const bool fallback_usable =
      fallback_ >= 0 && fallback_ != active_ &&
      judge(in.controllers[static_cast<std::size_t>(fallback_)], in.cycle) == Verdict::kUsable;
  if (fallback_usable) {
    watchdog_switch = fallback_;
    return 0.0;  // the fallback, seeded from zero, drives from the next cycle
  }
  const char* what = controller_bad_rejected_ ? "no valid sample" : "no sample";
  if (fallback_ < 0) {
    std::snprintf(fault_reason_, sizeof fault_reason_,
                  "watchdog: %s from controller %s for %d periods, no fallback", what,
                  ids_[static_cast<std::size_t>(active_)].c_str(), controller_bad_periods_);
  } else {
    std::snprintf(fault_reason_, sizeof fault_reason_,
                  "watchdog: %s from controller %s for %d periods, fallback %s unavailable", what,
                  ids_[static_cast<std::size_t>(active_)].c_str(), controller_bad_periods_,
                  ids_[static_cast<std::size_t>(fallback_)].c_str());
  }
  enter_fault(FaultCause::kControllerWatchdog);
  return 0.0;
}

void SupervisorCore::enter_running() {
  state_ = SupervisorState::kRunning;
  // A fresh limiter: an earlier overspeed must not shorten the next trip time.
  const LimitCounters& old = limiter_.counters();
  retired_limiter_counters_.rejected += old.rejected;
  retired_limiter_counters_.current_limit_hits += old.current_limit_hits;
  retired_limiter_counters_.speed_limit_hits += old.speed_limit_hits;
  limiter_ = DriveLimiter(limits_);
  last_applied_current_ = 0.0;
  controller_bad_periods_ = 0;
  controller_bad_rejected_ = false;
  rig_bad_periods_ = 0;
  rig_bad_rejected_ = false;
}

void SupervisorCore::enter_fault(FaultCause cause) {
  state_ = SupervisorState::kFault;
  fault_cause_ = cause;
  start_pending_ = false;
  last_applied_current_ = 0.0;
  ++trips_;
}

void SupervisorCore::schedule_next(unsigned long long cycle, int requested_switch,
                                   int watchdog_switch, bool start_requested,
                                   SupervisorDecision& d) {
  const unsigned long long next_cycle = cycle + 1;
  int target = active_;
  SwitchCause cause = SwitchCause::kScript;
  // Every entry due by the next cycle; after a gap in cycles the last one wins.
  while (script_next_ < script_count_ &&
         script_[static_cast<std::size_t>(script_next_)].cycle <= next_cycle) {
    target = script_[static_cast<std::size_t>(script_next_)].controller;
    ++script_next_;
  }
  if (requested_switch >= 0) {
    target = requested_switch;
    cause = SwitchCause::kOperator;
  }
  if (watchdog_switch >= 0) {
    target = watchdog_switch;
    cause = SwitchCause::kWatchdog;
  }
  if (target != active_) {
    pending_controller_ = target;
    switch_log_.push(SwitchRecord{next_cycle, active_, target, cause});
    d.switch_scheduled = true;
  }
  d.next_controller = target;
  const bool drives_next = state_ == SupervisorState::kRunning || start_pending_;
  if (drives_next && (target != active_ || start_requested)) {
    d.seed_controller = target;
    d.seed_cycle = next_cycle;
  }
}

void SupervisorCore::update_status(unsigned long long cycle) {
  SupervisorStatusSnapshot& s = status_;
  s.cycle = cycle;
  s.time_s = static_cast<double>(cycle) * period_;
  s.state = state_;
  s.active_controller = ids_[static_cast<std::size_t>(active_)];
  const LimitCounters& live = limiter_.counters();
  s.current_limit_hits = retired_limiter_counters_.current_limit_hits + live.current_limit_hits;
  s.speed_limit_hits =
      retired_limiter_counters_.speed_limit_hits + live.speed_limit_hits + speed_command_hits_;
  s.rejected_samples = rejected_samples_ + retired_limiter_counters_.rejected + live.rejected;
  s.trips = trips_;
  s.switches = switch_log_.total();
  s.watchdog_events = watchdog_events_;
  std::memcpy(s.fault_reason, fault_reason_, sizeof fault_reason_);
}

}  // namespace servo::supervision
