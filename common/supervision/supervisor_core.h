#pragma once
#include <array>
#include <string_view>

#include "control/drive_limiter.h"
#include "supervision/controller_id.h"
#include "supervision/supervisor_config.h"
#include "supervision/supervisor_decision.h"
#include "supervision/supervisor_inputs.h"
#include "supervision/supervisor_state.h"
#include "supervision/switch_log.h"

namespace servo::supervision {

// The supervisor's decisions, one step() per control period: which
// controller drives, what current reaches the drive, when to stop. Pure: no
// DDS, clocks or I/O, and step() never allocates. The service feeds it the
// samples of cycle k and carries out the decision.
//
// State machine (operator requests are applied at the start of step()):
//   IDLE --arm--> ARMED --start--> RUNNING (from the next cycle, so the
//   active controller can be seeded from zero current; auto_run starts in
//   RUNNING at cycle 0, the service seeding every controller at construction
//   as the in-process run does);  disarm: any state but FAULT -> IDLE at
//   once;  reset_fault: FAULT -> IDLE only if the fault's cause has cleared
//   in this cycle's samples (rig sample present and, for an overspeed,
//   |w_m| <= the limit; for a controller watchdog, the active controller's
//   sample usable); any protection -> FAULT. Illegal requests are refused
//   and reported in the decision, the state is unchanged.
//
// While RUNNING, with the rig sample and the active controller's sample
// usable, the current is exactly the in-process experiment's:
//   current = DriveLimiter::limit(cmd, w_m, period);
//   if (overspeed_time() > overspeed_trip_time) FAULT;  FAULT => current 0.
// The limiter restarts (overspeed time 0) on every entry into RUNNING.
//
// Documented choices:
// - A rejected controller sample (valid flag false, NaN/inf, or |current| >
//   reject_current, |speed command| > reject_speed) is never applied: the
//   current is 0 in that cycle, the sample is counted, and the next missing
//   sample holds that 0. Values between the limit and the plausibility bound
//   are accepted: the current is clamped, a speed command above the limit
//   (not applied here, the controller's own clamp should have caught it) is
//   counted as a speed-limit hit.
// - A missing (or stale) controller sample holds the last applied current,
//   re-limited against the latest speed, for at most N-1 periods: real-time
//   jitter should not jerk the motor. The N-th consecutive missing or
//   rejected period is a watchdog event: the current is 0 that cycle and the
//   fallback controller (configured, not the failed one, its sample usable
//   this cycle) drives from the next cycle, seeded; otherwise FAULT.
// - A missing rig sample holds like a missing controller sample (a fresh
//   controller command is still applied), limited with the last known speed,
//   and the overspeed time keeps accumulating on that speed: a dropout never
//   resets the trip timer. N missing periods -> FAULT. A rig sample with a
//   non-finite speed is rejected (counted, current 0) and counts as missing.
// - Watchdogs and overspeed run only while RUNNING; no current flows
//   otherwise. FAULT disables the drive.
// - Switches (operator, scripted, watchdog) take effect at the next cycle:
//   a request given with step(k), or a script entry for cycle k+1, is
//   announced in decision k with the seed request, and the incoming
//   controller's sample drives from k+1. If several coincide the watchdog
//   wins over the operator, the operator over the script. A script entry at
//   cycle 0 names the starting controller (it overrides initial_controller).
class SupervisorCore {
 public:
  // Throws std::invalid_argument when the config is refused (see validate()).
  explicit SupervisorCore(const SupervisorConfig& config);

  SupervisorDecision step(const SupervisorInputs& in);

  SupervisorState state() const { return state_; }
  int active_controller() const { return active_; }
  int controller_count() const { return controller_count_; }
  const ControllerId& controller_id(int index) const;
  int controller_index(std::string_view id) const;  // -1 when unknown
  const SwitchLog& switch_log() const { return switch_log_; }
  // As of the last step().
  const SupervisorStatusSnapshot& status() const { return status_; }

 private:
  enum class Verdict { kMissing, kRejected, kUsable };
  enum class FaultCause { kNone, kOverspeed, kControllerWatchdog, kRigWatchdog };
  struct ScriptEntry {
    unsigned long long cycle = 0;
    int controller = 0;
  };

  Verdict judge(const ControllerSampleInput& sample, unsigned long long cycle) const;
  OperatorOutcome apply_request(const SupervisorInputs& in, Verdict rig, int& requested_switch);
  bool fault_cause_cleared(const SupervisorInputs& in, Verdict rig) const;
  double run_cycle(const SupervisorInputs& in, Verdict rig, int& watchdog_switch);
  double watchdog_event(const SupervisorInputs& in, int& watchdog_switch);
  void enter_running();
  void enter_fault(FaultCause cause);
  void schedule_next(unsigned long long cycle, int requested_switch, int watchdog_switch,
                     bool start_requested, SupervisorDecision& d);
  void update_status(unsigned long long cycle);

  // Configuration, in fixed storage.
  DriveLimits limits_;
  double period_;
  double overspeed_trip_time_;
  int watchdog_periods_;
  double reject_current_;
  double reject_speed_;
  std::array<ControllerId, kMaxControllers> ids_{};
  int controller_count_ = 0;
  int fallback_ = -1;
  std::array<ScriptEntry, kMaxScriptedSwitches> script_{};
  int script_count_ = 0;
  int script_next_ = 0;

  SupervisorState state_ = SupervisorState::kIdle;
  int active_ = 0;
  int pending_controller_ = -1;  // drives from the next cycle
  bool start_pending_ = false;   // RUNNING from the next cycle
  FaultCause fault_cause_ = FaultCause::kNone;

  DriveLimiter limiter_;
  LimitCounters retired_limiter_counters_;  // of limiters replaced on restart
  double last_applied_current_ = 0.0;
  double last_motor_speed_ = 0.0;
  int controller_bad_periods_ = 0;
  bool controller_bad_rejected_ = false;  // a rejection among those periods
  int rig_bad_periods_ = 0;
  bool rig_bad_rejected_ = false;

  unsigned long rejected_samples_ = 0;
  unsigned long speed_command_hits_ = 0;
  unsigned long trips_ = 0;
  unsigned long watchdog_events_ = 0;
  char fault_reason_[kFaultReasonCapacity] = {};
  SwitchLog switch_log_;
  SupervisorStatusSnapshot status_;
};

}  // namespace servo::supervision
