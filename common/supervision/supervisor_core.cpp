#include "supervision/supervisor_core.h"

#include <cmath>
#include <cstdarg>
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

const char* to_string(OperatorAction action) {
  switch (action) {
    case OperatorAction::kNone:
      return "none";
    case OperatorAction::kArm:
      return "arm";
    case OperatorAction::kStart:
      return "start";
    case OperatorAction::kDisarm:
      return "disarm";
    case OperatorAction::kStop:
      return "stop";
    case OperatorAction::kCoast:
      return "coast";
    case OperatorAction::kResetFault:
      return "reset_fault";
    case OperatorAction::kSwitchController:
      return "switch_controller";
  }
  return "?";
}

int length_of(std::string_view text) { return static_cast<int>(text.size()); }

SpeedRampConfig ramp_config(const SupervisorConfig& c, double deceleration) {
  return SpeedRampConfig{c.period, c.limits.current_limit, deceleration, c.stop.speed_gain,
                         c.stop.standstill_speed};
}

// The drive's reason, or a placeholder when it gave none.
std::string_view drive_reason(const DriveStatus& drive) {
  const std::string_view reason = drive.reason_text();
  return reason.empty() ? std::string_view("no reason given") : reason;
}

}  // namespace

SupervisorCore::SupervisorCore(const SupervisorConfig& config)
    : limits_(validated(config).limits),
      period_(config.period),
      overspeed_trip_time_(config.overspeed_trip_time),
      hard_overspeed_speed_(config.hard_overspeed_fraction * config.limits.speed_limit),
      cycle_gap_is_fault_(config.cycle_gap_is_fault),
      watchdog_periods_(config.watchdog_periods),
      hold_periods_(config.hold_periods),
      reject_current_(config.reject_current),
      reject_speed_(config.effective_reject_speed()),
      limiter_(config.limits),
      slow_down_(ramp_config(config, config.stop.deceleration)),
      quick_stop_(ramp_config(config, config.stop.quick_stop_deceleration)),
      stop_settle_time_(config.stop.settle_time),
      run_cycles_(config.run_cycles) {
  controller_count_ = static_cast<int>(config.controllers.size());
  for (int i = 0; i < controller_count_; ++i)
    ids_[static_cast<std::size_t>(i)] =
        ControllerId(config.controllers[static_cast<std::size_t>(i)]);
  for (const std::string& id : config.controllers_needing_observer)
    needs_observer_[static_cast<std::size_t>(controller_index(id))] = true;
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
  // Once, here: a faulted or reset core waits for arm and start.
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

// Availability asks whether a controller is alive and sound, not whether its
// sample of this very cycle is here: in real time a shadow is not waited for,
// and while the driving controller is silent (only polled) the supervisor
// steps each cycle before any shadow's output of it can arrive, so judged by
// cycle k alone the fallback lapsed in step with the watchdog it was to answer
// (faults.active.realtime: "fallback pid unavailable"). A sound sample of k
// or k - 1 counts, as the observer's freshness does; a dead one lapses one
// period later than by k alone.
bool SupervisorCore::alive_and_sound(const ControllerSampleInput& s,
                                     unsigned long long cycle) const {
  if (!s.present || s.cycle > cycle || cycle - s.cycle > 1) return false;
  ControllerSampleInput as_of_now = s;
  as_of_now.cycle = cycle;
  return judge(as_of_now, cycle) == Verdict::kUsable;
}

bool SupervisorCore::observer_fresh(const SupervisorInputs& in) const {
  return in.observer.present && in.observer.cycle <= in.cycle && in.cycle - in.observer.cycle <= 1;
}

bool SupervisorCore::observer_available() const {
  return observer_stale_periods_ < watchdog_periods_;
}

bool SupervisorCore::controller_available(int controller) const {
  return unusable_periods_[static_cast<std::size_t>(controller)] < watchdog_periods_;
}

bool SupervisorCore::fallback_can_take_over() const {
  return fallback_ >= 0 && controller_available(fallback_) &&
         (!needs_observer(fallback_) || observer_available());
}

SupervisorDecision SupervisorCore::step(const SupervisorInputs& in) {
  SupervisorDecision d;
  const unsigned long trips_before = trips_;
  const unsigned long stops_before = stops_begun_;
  // Until this cycle's sample is judged, nothing is known to stop on.
  rig_usable_ = false;
  check_cycle_sequence(in.cycle);
  // What the previous step scheduled takes effect at this boundary.
  if (pending_controller_ >= 0) {
    active_ = pending_controller_;
    pending_controller_ = -1;
    controller_bad_periods_ = 0;
    controller_bad_rejected_ = false;
  }
  if (start_pending_) {
    start_pending_ = false;
    if (state_ == SupervisorState::kArmed) {
      enter_running();
      run_start_ = in.cycle;
    }
  }
  track_availability(in, d);

  Verdict rig = Verdict::kMissing;
  if (in.rig.present && in.rig.cycle == in.cycle)
    rig = std::isfinite(in.rig.motor_speed) ? Verdict::kUsable : Verdict::kRejected;
  rig_usable_ = rig == Verdict::kUsable;
  if (rig_usable_) last_motor_speed_ = in.rig.motor_speed;
  // The run's own end: a controlled stop, then IDLE to wait for the operator.
  if (state_ == SupervisorState::kRunning && run_cycles_ > 0 &&
      in.cycle >= run_start_ + run_cycles_) {
    begin_stop(slow_down_);
    d.run_ended = true;
  }
  check_drive(in.drive);

  int requested_switch = -1;
  d.operator_outcome = apply_request(in, rig, requested_switch);
  const bool start_requested = start_pending_;

  int observer_switch = -1;
  if (state_ == SupervisorState::kArmed || state_ == SupervisorState::kRunning)
    observer_switch = observer_event();

  d.active_controller = active_;
  int watchdog_switch = -1;
  bool restart_switch = false;
  double current = 0.0;
  if (state_ == SupervisorState::kRunning) {
    current = run_cycle(in, rig, watchdog_switch, restart_switch);
    last_applied_current_ = current;
  }
  // A stop begun in this step (disarm, the run's end, a trip) takes its
  // first period now.
  if (stopping()) {
    current = stop_cycle(in, rig, d);
    last_applied_current_ = current;
  }
  d.fault_entered = trips_ != trips_before;
  d.stop_started = stops_begun_ != stops_before;
  d.current = current;
  d.last_applied_current = current;
  d.enable = state_ == SupervisorState::kArmed || state_ == SupervisorState::kRunning || stopping();
  schedule_next(in.cycle, requested_switch, watchdog_switch, restart_switch, observer_switch,
                start_requested, d);
  update_status(in.cycle);
  d.status = status_;
  return d;
}

void SupervisorCore::check_cycle_sequence(unsigned long long cycle) {
  const bool broken = have_cycle_ && cycle != previous_cycle_ + 1;
  const unsigned long long previous = previous_cycle_;
  have_cycle_ = true;
  previous_cycle_ = cycle;
  if (!broken || !cycle_gap_is_fault_) return;
  // Nobody tracked the ramp in between: the speed it would follow is gone.
  if (state_ == SupervisorState::kFault) abandon_stop();
  if (state_ != SupervisorState::kArmed && state_ != SupervisorState::kRunning &&
      state_ != SupervisorState::kStopping)
    return;
  // Frozen, or cycles lost: whatever the samples say now, nobody was in
  // charge in between.
  if (cycle > previous)
    trip(FaultCause::kCycleGap, "cycle gap: cycle %llu after %llu, %llu cycles not supervised",
         cycle, previous, cycle - previous - 1);
  else
    trip(FaultCause::kCycleGap, "cycle sequence broken: cycle %llu after %llu", cycle, previous);
}

void SupervisorCore::track_availability(const SupervisorInputs& in, SupervisorDecision& d) {
  for (int i = 0; i < controller_count_; ++i) {
    const bool before = controller_available(i);
    int& unusable = unusable_periods_[static_cast<std::size_t>(i)];
    if (alive_and_sound(in.controllers[static_cast<std::size_t>(i)], in.cycle))
      unusable = 0;
    else if (unusable < watchdog_periods_)
      ++unusable;
    if (before != controller_available(i)) d.controller_availability_changed |= 1u << i;
  }
  const bool observer_before = observer_available();
  // Without RigState(k - 1) there is no estimate of k - 1 to miss: a dead
  // rig starves the observer too, and that loss is the rig watchdog's to
  // name (faults.rig.lockstep once read "observer lost" when the observer
  // had also missed the rig's last sample).
  if (observer_fresh(in))
    observer_stale_periods_ = 0;
  else if (previous_rig_present_ && observer_stale_periods_ < watchdog_periods_)
    ++observer_stale_periods_;
  previous_rig_present_ = in.rig.present && in.rig.cycle == in.cycle;
  d.observer_availability_changed = observer_before != observer_available();
}

void SupervisorCore::check_drive(const DriveStatus& drive) {
  if (!drive.present) return;
  const bool new_fault = drive.fault && !drive_fault_seen_;
  const bool new_latch = drive.safe_stop_latched && !drive_latch_seen_;
  drive_fault_seen_ = drive.fault;
  drive_latch_seen_ = drive.safe_stop_latched;
  // The drive stops itself: a FAULT's stop gives way to it.
  if (state_ == SupervisorState::kFault && (new_fault || new_latch)) abandon_stop();
  const bool running = state_ == SupervisorState::kRunning || state_ == SupervisorState::kStopping;
  if (!running && state_ != SupervisorState::kArmed) return;
  // ARMED: the drive may still report the latch this arm's enable releases.
  const std::string_view why = drive_reason(drive);
  if (drive.fault && (running || new_fault)) {
    trip(FaultCause::kDriveFault, "drive fault 0x%04X: %.*s", drive.error_code, length_of(why),
         why.data());
    return;
  }
  if (drive.safe_stop_latched && (running || new_latch))
    trip(FaultCause::kDriveSafeStop, "drive safe stop: %.*s", length_of(why), why.data());
}

int SupervisorCore::observer_event() {
  if (observer_available() || !needs_observer(active_)) return -1;
  ++watchdog_events_;
  const char* active = ids_[static_cast<std::size_t>(active_)].c_str();
  if (fallback_ < 0) {
    trip(FaultCause::kObserverLost,
         "observer lost: no estimate for %d periods, controller %s needs it, no fallback",
         observer_stale_periods_, active);
    return -1;
  }
  const char* fallback = ids_[static_cast<std::size_t>(fallback_)].c_str();
  if (needs_observer(fallback_)) {
    trip(FaultCause::kObserverLost,
         "observer lost: no estimate for %d periods, controller %s and fallback %s need it",
         observer_stale_periods_, active, fallback);
    return -1;
  }
  // Available over the watchdog's periods, as for the controller watchdog.
  if (!controller_available(fallback_)) {
    trip(FaultCause::kObserverLost,
         "observer lost: no estimate for %d periods, controller %s needs it, fallback %s "
         "unavailable",
         observer_stale_periods_, active, fallback);
    return -1;
  }
  return fallback_;
}

OperatorOutcome SupervisorCore::apply_request(const SupervisorInputs& in, Verdict rig,
                                              int& requested_switch) {
  const OperatorAction action = in.request.action;
  if (action == OperatorAction::kNone) return OperatorOutcome::kNone;
  const char* why = nullptr;
  const OperatorOutcome outcome = decide_request(in, rig, requested_switch, why);
  last_operator_outcome_ = outcome;
  // Only a switch names a controller.
  const std::string_view id =
      action == OperatorAction::kSwitchController ? in.request.controller_id : std::string_view();
  std::snprintf(operator_result_, sizeof operator_result_, "%s%s%.*s: %s%s%s", to_string(action),
                id.empty() ? "" : " ", length_of(id), id.empty() ? "" : id.data(),
                to_string(outcome), why ? " - " : "", why ? why : "");
  return outcome;
}

OperatorOutcome SupervisorCore::decide_request(const SupervisorInputs& in, Verdict rig,
                                               int& requested_switch, const char*& why) {
  switch (in.request.action) {
    case OperatorAction::kNone:
      return OperatorOutcome::kNone;
    case OperatorAction::kArm:
      if (state_ != SupervisorState::kIdle) break;
      state_ = SupervisorState::kArmed;
      return OperatorOutcome::kAccepted;
    case OperatorAction::kStart:
      if (state_ != SupervisorState::kArmed) break;
      // The arm's enable edge releases a drive's latch; one still reported
      // here did not release.
      if (in.drive.present && in.drive.fault) {
        why = "the drive reports a fault";
        return OperatorOutcome::kRefusedCauseActive;
      }
      if (in.drive.present && in.drive.safe_stop_latched) {
        why = "the drive's safe stop is latched";
        return OperatorOutcome::kRefusedCauseActive;
      }
      start_pending_ = true;
      return OperatorOutcome::kAccepted;
    case OperatorAction::kDisarm:
    case OperatorAction::kStop:
      if (state_ == SupervisorState::kFault) break;
      start_pending_ = false;
      if (state_ == SupervisorState::kRunning)
        begin_stop(slow_down_);
      else if (state_ != SupervisorState::kStopping)
        state_ = SupervisorState::kIdle;
      return OperatorOutcome::kAccepted;
    case OperatorAction::kCoast:
      abandon_stop();
      start_pending_ = false;
      if (state_ != SupervisorState::kFault) state_ = SupervisorState::kIdle;
      return OperatorOutcome::kAccepted;
    case OperatorAction::kResetFault:
      if (state_ != SupervisorState::kFault) break;
      if (stopping()) {
        why = "the fault's stop is still ramping";
        return OperatorOutcome::kRefusedCauseActive;
      }
      if (!fault_cause_cleared(in, rig)) {
        why = fault_reason_;
        return OperatorOutcome::kRefusedCauseActive;
      }
      state_ = SupervisorState::kIdle;
      fault_cause_ = FaultCause::kNone;
      fault_reason_[0] = '\0';
      return OperatorOutcome::kAccepted;
    case OperatorAction::kSwitchController: {
      const int index = controller_index(in.request.controller_id);
      if (index < 0) return OperatorOutcome::kUnknownController;
      if (needs_observer(index) && !observer_available()) {
        why = "needs the lost observer";
        return OperatorOutcome::kRefusedCauseActive;
      }
      requested_switch = index;
      return OperatorOutcome::kAccepted;
    }
  }
  why = to_string(state_);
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
    case FaultCause::kObserverLost:
      return observer_fresh(in);
    // Released by the drive on the next arm; start checks it again.
    case FaultCause::kDriveFault:
    case FaultCause::kDriveSafeStop:
    case FaultCause::kCycleGap:
    case FaultCause::kRigWatchdog:
    case FaultCause::kNone:
      return true;
  }
  return true;
}

double SupervisorCore::run_cycle(const SupervisorInputs& in, Verdict rig, int& watchdog_switch,
                                 bool& restart_switch) {
  if (rig == Verdict::kUsable) {
    rig_bad_periods_ = 0;
    rig_bad_rejected_ = false;
    if (std::fabs(in.rig.motor_speed) > hard_overspeed_speed_) {
      trip(FaultCause::kOverspeed,
           "hard overspeed: |w_m| %.1f rad/s above %.1f rad/s (%.0f %% of the limit)",
           std::fabs(in.rig.motor_speed), hard_overspeed_speed_,
           100.0 * hard_overspeed_speed_ / limits_.speed_limit);
      return 0.0;
    }
  } else {
    ++rig_bad_periods_;
    if (rig == Verdict::kRejected) {
      ++rejected_samples_;
      rig_bad_rejected_ = true;
    }
    if (rig_bad_periods_ >= watchdog_periods_) {
      ++watchdog_events_;
      trip(FaultCause::kRigWatchdog, "rig sample %s for %d periods",
           rig_bad_rejected_ ? "missing or invalid" : "missing", rig_bad_periods_);
      return 0.0;
    }
  }

  const ControllerSampleInput& sample = in.controllers[static_cast<std::size_t>(active_)];
  const Verdict verdict = judge(sample, in.cycle);
  if (verdict != Verdict::kMissing && sample.restarted) {
    restart_event(watchdog_switch);
    restart_switch = watchdog_switch >= 0;
    return 0.0;
  }
  double command = 0.0;
  switch (verdict) {
    case Verdict::kUsable:
      controller_bad_periods_ = 0;
      controller_bad_rejected_ = false;
      command = sample.current_command;
      if (std::fabs(sample.speed_command) > limits_.speed_limit) ++speed_command_hits_;
      break;
    case Verdict::kMissing:
      ++controller_bad_periods_;
      // Hold through jitter, then no current until the watchdog acts.
      command = controller_bad_periods_ <= hold_periods_ ? last_applied_current_ : 0.0;
      break;
    case Verdict::kRejected:
      ++controller_bad_periods_;
      ++rejected_samples_;
      controller_bad_rejected_ = true;
      command = 0.0;  // never apply garbage
      break;
  }
  // Without RigState(k) no controller can answer k: a dead rig is the rig watchdog's to name
  // (faults.rig.realtime once read "no sample from controller" when the active one had also
  // missed the rig's last sample). The held current still ends after hold_periods.
  if (controller_bad_periods_ >= watchdog_periods_ && rig != Verdict::kMissing) {
    command = watchdog_event(watchdog_switch);
    if (state_ == SupervisorState::kFault) return 0.0;
  }

  // Without a trustworthy speed the limiter cannot act: no current.
  if (rig == Verdict::kRejected) return 0.0;
  const double current = limiter_.limit(command, last_motor_speed_, period_);
  if (limiter_.overspeed_time() > overspeed_trip_time_) {
    trip(FaultCause::kOverspeed, "overspeed: |w_m| %.1f rad/s above %.1f rad/s for %.2f s",
         std::fabs(last_motor_speed_), limits_.speed_limit, limiter_.overspeed_time());
    return 0.0;
  }
  return current;
}

double SupervisorCore::watchdog_event(int& watchdog_switch) {
  char why[kFaultReasonCapacity];
  std::snprintf(why, sizeof why, "watchdog: %s from controller %s for %d periods",
                controller_bad_rejected_ ? "no valid sample" : "no sample",
                ids_[static_cast<std::size_t>(active_)].c_str(), controller_bad_periods_);
  fall_back_or_trip(why, watchdog_switch);
  return 0.0;  // the fallback, seeded from zero, drives from the next cycle
}

void SupervisorCore::restart_event(int& watchdog_switch) {
  // Its observer and model states are new: driving on with them would be a
  // jump the operator never asked for. A shadow until switched to again.
  char why[kFaultReasonCapacity];
  std::snprintf(why, sizeof why, "controller %s restarted (its state began anew)",
                ids_[static_cast<std::size_t>(active_)].c_str());
  fall_back_or_trip(why, watchdog_switch);
}

void SupervisorCore::fall_back_or_trip(const char* why, int& watchdog_switch) {
  ++watchdog_events_;
  // The fallback is taken when it is available (a usable sample within the
  // last watchdog_periods, as status.fallback_available says), not only when
  // its sample of this very cycle is here: in real time the supervisor does
  // not wait for a shadow, so that sample is often still on its way.
  if (fallback_ != active_ && fallback_can_take_over()) {
    watchdog_switch = fallback_;
    return;
  }
  if (fallback_ < 0)
    trip(FaultCause::kControllerWatchdog, "%s, no fallback", why);
  else
    trip(FaultCause::kControllerWatchdog, "%s, fallback %s unavailable", why,
         ids_[static_cast<std::size_t>(fallback_)].c_str());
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

void SupervisorCore::trip(FaultCause cause, const char* format, ...) {
  va_list args;
  va_start(args, format);
  std::vsnprintf(fault_reason_, sizeof fault_reason_, format, args);
  va_end(args);
  enter_fault(cause);
}

void SupervisorCore::enter_fault(FaultCause cause) {
  const bool moving = state_ == SupervisorState::kRunning || state_ == SupervisorState::kStopping;
  // With a sound speed of this cycle the supervisor can still stop the
  // motor itself; without one (or when the drive stops itself) it disables.
  const bool ramp = moving && rig_usable_ &&
                    (cause == FaultCause::kOverspeed || cause == FaultCause::kControllerWatchdog ||
                     cause == FaultCause::kObserverLost);
  abandon_stop();
  state_ = SupervisorState::kFault;
  fault_cause_ = cause;
  start_pending_ = false;
  last_applied_current_ = 0.0;
  ++trips_;
  if (ramp) begin_stop(quick_stop_);
}

void SupervisorCore::begin_stop(SpeedRamp& ramp) {
  if (state_ != SupervisorState::kFault) state_ = SupervisorState::kStopping;
  const double speed = last_motor_speed_;
  ramp.start(speed, ramp.ramp_time(speed) + stop_settle_time_);
  stop_ = &ramp;
  rig_bad_periods_ = 0;
  rig_bad_rejected_ = false;
  ++stops_begun_;
}

void SupervisorCore::abandon_stop() {
  if (stop_) stop_->cancel();
  stop_ = nullptr;
}

double SupervisorCore::stop_cycle(const SupervisorInputs& in, Verdict rig, SupervisorDecision& d) {
  if (rig == Verdict::kUsable) {
    rig_bad_periods_ = 0;
  } else if (++rig_bad_periods_ >= watchdog_periods_) {
    ++watchdog_events_;
    if (state_ == SupervisorState::kStopping)
      trip(FaultCause::kRigWatchdog, "rig sample missing for %d periods while stopping",
           rig_bad_periods_);
    abandon_stop();
    d.stop_ended = true;
    return 0.0;
  }
  // Without this cycle's speed the ramp runs on with no current.
  const double speed = rig == Verdict::kUsable ? in.rig.motor_speed : std::nan("");
  const double current = stop_->step(speed);
  if (stop_->active()) return current;
  d.stop_ended = true;
  d.stop_stood_still = stop_->stood_still();
  stop_ = nullptr;
  if (state_ == SupervisorState::kStopping) state_ = SupervisorState::kIdle;
  return 0.0;
}

void SupervisorCore::schedule_next(unsigned long long cycle, int requested_switch,
                                   int watchdog_switch, bool restart_switch, int observer_switch,
                                   bool start_requested, SupervisorDecision& d) {
  const unsigned long long next_cycle = cycle + 1;
  int target = active_;
  SwitchCause cause = SwitchCause::kScript;
  // Every entry due by the next cycle; after a gap in cycles the last one wins.
  while (script_next_ < script_count_ &&
         script_[static_cast<std::size_t>(script_next_)].cycle <= next_cycle) {
    const int scripted = script_[static_cast<std::size_t>(script_next_)].controller;
    // Never onto stale estimates: the entry is skipped.
    if (!needs_observer(scripted) || observer_available()) target = scripted;
    ++script_next_;
  }
  if (requested_switch >= 0) {
    target = requested_switch;
    cause = SwitchCause::kOperator;
  }
  if (observer_switch >= 0) {
    target = observer_switch;
    cause = SwitchCause::kObserverLost;
  }
  if (watchdog_switch >= 0) {
    target = watchdog_switch;
    cause = restart_switch ? SwitchCause::kControllerRestarted : SwitchCause::kWatchdog;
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
  s.stop_active = stopping();
  s.stop_ramp_speed = stopping() ? stop_->ramp_speed() : 0.0;
  std::memcpy(s.fault_reason, fault_reason_, sizeof fault_reason_);
  for (int i = 0; i < kMaxControllers; ++i)
    s.controller_available[static_cast<std::size_t>(i)] =
        i < controller_count_ && controller_available(i);
  s.fallback_available = fallback_can_take_over();
  s.observer_available = observer_available();
  s.last_operator_outcome = last_operator_outcome_;
  std::memcpy(s.operator_result, operator_result_, sizeof operator_result_);
}

}  // namespace servo::supervision
