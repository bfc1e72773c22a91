#pragma once
#include <array>
#include <string_view>

#include "control/drive_limiter.h"
#include "control/speed_ramp.h"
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
//
//            arm            start (RUNNING from the next cycle)
//   IDLE ---------> ARMED ---------> RUNNING
//    ^  <-----------  |                 |  disarm, stop, end of the run
//    |     disarm     |                 v
//    |<------------------------------ STOPPING (the stop ramp, then IDLE)
//    |                v                  |
//    +--- reset --- FAULT <--- any protection (ARMED, RUNNING, STOPPING)
//
// - A controlled stop: from RUNNING, disarm, stop and the end of a run go
//   to STOPPING, where the supervisor's own ramp (StopConfig, SpeedRamp)
//   decelerates the motor to standstill within the current limit, the drive
//   enabled; then IDLE, the drive disabled (decision stop_ended). The
//   controllers' outputs are not applied while stopping.
// - The trips that leave a speed to track (overspeed, a controller watchdog
//   or restart without a fallback, the observer lost without one), taken in
//   RUNNING or STOPPING with this cycle's rig sample usable, enter FAULT
//   with the same ramp at quick_stop_deceleration, the drive enabled until
//   it ends. The others disable at once: a drive fault or the drive's own
//   latched stop (the drive is stopping itself), a lost rig sample or a cycle
//   gap (no trustworthy speed: the drive's own quick stop on lost commands
//   is what stops it). A stop that loses its rig sample for
//   watchdog_periods ends disabled (STOPPING trips "rig sample missing").
// - coast: any state -> IDLE at once, the drive disabled, any stop
//   abandoned (in FAULT it stays FAULT): the only request that lets the
//   motor coast.
// - A fault is latched. FAULT leaves only by reset_fault, to IDLE; current
//   flows again only after arm and start. reset_fault is refused while the
//   fault's stop still ramps, and while the fault's cause persists in this
//   cycle's samples (the rig sample must be
//   present; an overspeed needs |w_m| <= the limit, a controller watchdog the
//   active controller's sample usable, an observer loss a fresh estimate). A
//   drive fault or drive safe stop does not block the reset: the drive
//   releases its own latch on the enable edge of the next arm, and start is
//   refused while the drive still reports it.
// - auto_run puts the core in RUNNING at construction, once: it never
//   restarts a faulted or reset system, which waits for arm and start.
// - run_cycles > 0: a run ends by itself that many cycles after it entered
//   RUNNING: STOPPING at that cycle, decision run_ended; the operator arms
//   and starts the next one once it is IDLE.
// - disarm and stop: RUNNING -> STOPPING; ARMED, IDLE -> IDLE at once;
//   STOPPING goes on stopping; refused in FAULT. Illegal requests are
//   refused and reported (decision, status: last_operator_outcome,
//   operator_result); the state is unchanged.
//
// Protections, each naming its cause in fault_reason (fixed storage):
// - Cycle sequence (ARMED, RUNNING; with cycle_gap_is_fault, which the
//   service must set once it steps every cycle once): a step() whose cycle is not the previous
//   one + 1 is a FAULT: "cycle gap: ..." when it jumps ahead (the supervisor
//   was frozen, or skipped cycles), "cycle sequence broken: ..." when it
//   repeats or goes back (a restarted rig). The first step() sets the
//   sequence. So the service steps every cycle once, a missing sample marked
//   missing, and drops a late sample of a cycle it has already stepped.
// - Drive status (ARMED, RUNNING): a drive fault is a FAULT "drive fault
//   0xCODE: reason", the drive's own latched safe stop a FAULT "drive safe
//   stop: reason". In RUNNING any such report trips; in ARMED only a new one
//   (the drive may still report the latch it releases on this arm).
// - Overspeed (RUNNING): |w_m| above hard_overspeed_fraction x speed_limit
//   in one sample trips at once ("hard overspeed"); above the limit for
//   longer than overspeed_trip_time trips as before ("overspeed").
// - Watchdogs (RUNNING): rig sample missing N periods -> FAULT; active
//   controller's sample missing or rejected N periods -> fallback or FAULT.
// - Restart (RUNNING): the active controller's sample marked restarted (its
//   process was replaced: it came back before the watchdog's N periods, with
//   a state begun anew) is not applied: the fallback drives from the next
//   cycle (cause "controller restarted"), else FAULT. The restarted one is a
//   shadow, available again, until a switch asks for it.
// - Observer (ARMED, RUNNING): no fresh estimate for N periods while the
//   active controller needs it (controllers_needing_observer) -> a switch to
//   the fallback (cause "observer lost"), if the fallback does not need the
//   observer and is available; otherwise FAULT "observer
//   lost: ...". While the observer is lost, operator switches to a controller
//   that needs it are refused and such script entries are skipped. A period
//   whose previous rig sample is missing does not count as stale (nothing
//   could be estimated): a dead rig trips as the rig's loss.
// - Availability, reported in every state, never waited for: a controller is
//   unavailable after N periods in a row without a sound sample of that cycle
//   or the one before (missing, stale or rejected), and available again with
//   its next sound sample; the observer likewise with fresh estimates.
//   N is watchdog_periods throughout.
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
//   re-limited against the latest speed, for hold_periods (< N) periods:
//   real-time jitter should not jerk the motor. Then 0 A until the sample
//   comes back or the watchdog acts: a dead controller's last current is not
//   driven on for a long watchdog. The N-th consecutive missing or
//   rejected period is a watchdog event: the current is 0 that cycle and the
//   fallback controller (configured, not the failed one, available, and the
//   observer available if it needs it) drives from the
//   next cycle, seeded; otherwise FAULT.
// - The observer switch is bumpless like an operator's: the active
//   controller's command still applies that cycle, the fallback is seeded
//   with it.
// - A missing rig sample holds like a missing controller sample (a fresh
//   controller command is still applied), limited with the last known speed,
//   and the overspeed time keeps accumulating on that speed: a dropout never
//   resets the trip timer. N missing periods -> FAULT. A rig sample with a
//   non-finite speed is rejected (counted, current 0) and counts as missing.
// - No current flows unless RUNNING. FAULT disables the drive.
// - Switches (operator, scripted, watchdog, observer) take effect at the next
//   cycle: a request given with step(k), or a script entry for cycle k+1, is
//   announced in decision k with the seed request, and the incoming
//   controller's sample drives from k+1. If several coincide the watchdog
//   wins over the observer's, that over the operator, the operator over the
//   script. A script entry at cycle 0 names the starting controller (it
//   overrides initial_controller).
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
  enum class FaultCause {
    kNone,
    kOverspeed,
    kControllerWatchdog,
    kRigWatchdog,
    kCycleGap,
    kObserverLost,
    kDriveFault,
    kDriveSafeStop
  };
  struct ScriptEntry {
    unsigned long long cycle = 0;
    int controller = 0;
  };

  Verdict judge(const ControllerSampleInput& sample, unsigned long long cycle) const;
  bool alive_and_sound(const ControllerSampleInput& sample, unsigned long long cycle) const;
  bool observer_fresh(const SupervisorInputs& in) const;
  bool needs_observer(int controller) const {
    return needs_observer_[static_cast<std::size_t>(controller)];
  }
  void track_availability(const SupervisorInputs& in, SupervisorDecision& d);
  void check_cycle_sequence(unsigned long long cycle);
  void check_drive(const DriveStatus& drive);
  int observer_event();
  bool observer_available() const;
  bool controller_available(int controller) const;
  bool fallback_can_take_over() const;
  // Applies the request and writes operator_result.
  OperatorOutcome apply_request(const SupervisorInputs& in, Verdict rig, int& requested_switch);
  // `why` is set to a refusal's reason where there is more to say.
  OperatorOutcome decide_request(const SupervisorInputs& in, Verdict rig, int& requested_switch,
                                 const char*& why);
  bool fault_cause_cleared(const SupervisorInputs& in, Verdict rig) const;
  double run_cycle(const SupervisorInputs& in, Verdict rig, int& watchdog_switch,
                   bool& restart_switch);
  double watchdog_event(int& watchdog_switch);
  void restart_event(int& watchdog_switch);
  // A watchdog event of the active controller, `why` it happened: the
  // fallback drives from the next cycle when it can take over, else FAULT
  // "<why>, no fallback" or "<why>, fallback F unavailable".
  void fall_back_or_trip(const char* why, int& watchdog_switch);
  void enter_running();
  // Starts the stop ramp from the last usable motor speed.
  void begin_stop(SpeedRamp& ramp);
  // One period of the stop in progress: its current; ends it when done.
  double stop_cycle(const SupervisorInputs& in, Verdict rig, SupervisorDecision& d);
  void abandon_stop();
  bool stopping() const { return stop_ != nullptr; }
  // Formats fault_reason (printf-style) and enters FAULT.
  [[gnu::format(printf, 3, 4)]] void trip(FaultCause cause, const char* format, ...);
  void enter_fault(FaultCause cause);
  void schedule_next(unsigned long long cycle, int requested_switch, int watchdog_switch,
                     bool restart_switch, int observer_switch, bool start_requested,
                     SupervisorDecision& d);
  void update_status(unsigned long long cycle);

  // Configuration, in fixed storage.
  DriveLimits limits_;
  double period_;
  double overspeed_trip_time_;
  double hard_overspeed_speed_;  // rad/s
  bool cycle_gap_is_fault_;
  int watchdog_periods_;
  int hold_periods_;
  double reject_current_;
  double reject_speed_;
  std::array<ControllerId, kMaxControllers> ids_{};
  int controller_count_ = 0;
  int fallback_ = -1;
  std::array<bool, kMaxControllers> needs_observer_{};
  std::array<ScriptEntry, kMaxScriptedSwitches> script_{};
  int script_count_ = 0;
  int script_next_ = 0;

  SupervisorState state_ = SupervisorState::kIdle;
  int active_ = 0;
  int pending_controller_ = -1;  // drives from the next cycle
  bool start_pending_ = false;   // RUNNING from the next cycle
  FaultCause fault_cause_ = FaultCause::kNone;

  DriveLimiter limiter_;
  // The stop ramps: disarm, stop and the end of a run; the FAULT's stop.
  SpeedRamp slow_down_;
  SpeedRamp quick_stop_;
  double stop_settle_time_;
  SpeedRamp* stop_ = nullptr;  // the ramp that drives the motor now, if any
  bool rig_usable_ = false;    // this step's rig sample
  unsigned long stops_begun_ = 0;
  LimitCounters retired_limiter_counters_;  // of limiters replaced on restart
  double last_applied_current_ = 0.0;
  double last_motor_speed_ = 0.0;
  int controller_bad_periods_ = 0;
  bool controller_bad_rejected_ = false;  // a rejection among those periods
  int rig_bad_periods_ = 0;
  bool rig_bad_rejected_ = false;

  unsigned long long run_cycles_ = 0;
  unsigned long long run_start_ = 0;  // the cycle the current run entered RUNNING
  bool have_cycle_ = false;           // a step() has set the sequence
  unsigned long long previous_cycle_ = 0;
  std::array<int, kMaxControllers> unusable_periods_{};  // for availability
  int observer_stale_periods_ = 0;
  bool drive_fault_seen_ = false;  // in the last present drive status
  bool drive_latch_seen_ = false;

  unsigned long rejected_samples_ = 0;
  unsigned long speed_command_hits_ = 0;
  unsigned long trips_ = 0;
  bool previous_rig_present_ = true;  // RigState of the previous step's cycle
  unsigned long watchdog_events_ = 0;
  char fault_reason_[kFaultReasonCapacity] = {};
  OperatorOutcome last_operator_outcome_ = OperatorOutcome::kNone;
  char operator_result_[kOperatorResultCapacity] = {};
  SwitchLog switch_log_;
  SupervisorStatusSnapshot status_;
};

}  // namespace servo::supervision
