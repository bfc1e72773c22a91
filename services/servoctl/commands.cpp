#include "servoctl/commands.h"

#include <signal.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "dds/participant.h"
#include "dds/reader.h"
#include "dds/topics.h"
#include "dds/writer.h"
#include "runtime/stop_signals.h"
#include "service/bus_qos.h"
#include "service/default_system.h"
#include "service/service_roster.h"
#include "service/system_config.h"
#include "servoctl/operator_rules.h"
#include "servoctl/text_format.h"
#include "wire/enum_names.h"

namespace servo::servoctl {

namespace {

using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

// The longest a wait blocks before it looks at the stop flag again.
constexpr milliseconds kSlice(50);
// Operator commands: the supervisor's reader is volatile, and may match
// after this writer does; a lost command is resent at this interval.
constexpr milliseconds kResendInterval(250);
constexpr int kMaxSends = 6;
constexpr milliseconds kWatchPeriod(500);

bool g_output_broken = false;

// Writes a result to stdout at once (pipes see every line); a closed stdout
// (`| head`) stops the command quietly.
bool emit(const std::string& text) {
  if (g_output_broken) return false;
  if (std::fputs(text.c_str(), stdout) < 0 || std::fflush(stdout) != 0) {
    g_output_broken = true;
    runtime::request_stop();
    return false;
  }
  return true;
}

bool stopped() { return runtime::stop_requested(); }

// The exit status of a command cut short by a signal; 0 when stdout closed.
int interrupted_status() {
  if (g_output_broken) return 0;
  const int sig = runtime::stop_signal();
  return 128 + (sig != 0 ? sig : SIGINT);
}

Clock::time_point deadline_after(double seconds) {
  return Clock::now() +
         std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
}

std::string seconds_text(double s) { return format_double(s) + " s"; }

// Readers that only watch: best effort matches a reliable writer too, and
// never holds a lockstep writer back.
dds::EndpointQos monitor_qos(int depth) {
  dds::EndpointQos q;
  q.reliability = dds::Reliability::kBestEffort;
  q.depth = depth;
  return q;
}

struct Session {
  explicit Session(const Invocation& i) : inv(i) {}
  const Invocation& inv;
  service::SystemConfig system;
  std::unique_ptr<dds::Participant> participant;

  double wait(double fallback) const { return inv.timeout_s.value_or(fallback); }
  std::string domain() const {
    return "DDS domain " + std::to_string(participant ? participant->domain_id() : 0);
  }
};

// Waits up to `until` for heartbeats, keeping them; false when stopped.
bool listen(service::ServiceRoster& heartbeats, Clock::time_point until) {
  while (!stopped()) {
    const auto now = Clock::now();
    if (now >= until) break;
    heartbeats.wait_for_heartbeat(std::min<Clock::duration>(kSlice, until - now));
  }
  heartbeats.poll();
  return !stopped();
}

bool peer_known(const Session& s, const std::string& name) {
  return s.participant->discovery().wait_for_participants({name}, std::chrono::nanoseconds(0));
}

std::string peers_text(const Session& s) {
  std::string out;
  for (const auto& n : s.participant->discovery().participant_names())
    out += (out.empty() ? "" : ", ") + n;
  return out.empty() ? "nobody" : out;
}

// Why no SupervisorStatus arrives, from what the heartbeats say.
std::string explain_silence(const Session& s, service::ServiceRoster& heartbeats) {
  heartbeats.poll();
  const ServiceStatus* sup = heartbeats.find("supervisor");
  const ServiceStatus* rig = heartbeats.find("rig");
  if (!sup)
    return "no heartbeat from the supervisor either: is servo-supervisor running in " + s.domain() +
           " ($SERVO_DDS_DOMAIN)?";
  const std::string sup_pid = "the supervisor (pid " + std::to_string(sup->pid()) + ")";
  if (!sup->ready())
    return sup_pid +
           " is up but not ready: it waits for the rig, observer and controllers to match";
  if (!rig) return sup_pid + " is ready but the rig sends no heartbeat: no rig, no cycle to report";
  const std::string rig_pid = "the rig (pid " + std::to_string(rig->pid()) + ")";
  if (rig->detail().to_string() == "done")
    return rig_pid + " finished its experiment at cycle " + std::to_string(rig->cycle()) +
           ": the supervisor has no cycle to report";
  if (!rig->ready() || rig->cycle() == 0)
    return rig_pid +
           " has not started cycling: it waits until every service is ready (see "
           "`servoctl list`)";
  return sup_pid + " and " + rig_pid + " (cycle " + std::to_string(rig->cycle()) +
         ") are up, yet no status arrived";
}

// The oldest unread status, waiting until `deadline`; false at the deadline or on stop.
bool next_status(dds::Reader<SupervisorStatus>& reader, SupervisorStatus& out,
                 Clock::time_point deadline) {
  while (!stopped()) {
    const auto now = Clock::now();
    if (now >= deadline) return reader.take(out);
    if (reader.wait_take(out, std::min<Clock::duration>(kSlice, deadline - now))) return true;
  }
  return false;
}

// The first status: up to `wait` once the supervisor's participant is
// discovered, discovery itself bounded by --discovery-timeout. On failure,
// `why` says what was found.
bool first_status(const Session& s, dds::Reader<SupervisorStatus>& reader,
                  service::ServiceRoster& heartbeats, SupervisorStatus& out, double wait,
                  std::string& why) {
  const auto data_wait =
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(wait));
  auto data_deadline = Clock::now() + data_wait;
  const auto discovery_deadline = deadline_after(s.inv.discovery_timeout_s);
  bool discovered = false;
  while (!stopped()) {
    const auto now = Clock::now();
    if (!discovered && peer_known(s, "supervisor")) {
      discovered = true;
      data_deadline = std::max(data_deadline, now + data_wait);
    }
    const auto limit = discovered ? data_deadline : std::max(data_deadline, discovery_deadline);
    if (now >= limit) break;
    if (reader.wait_take(out, std::min<Clock::duration>(kSlice, limit - now))) return true;
  }
  if (stopped()) return false;
  if (reader.take(out)) return true;
  if (!discovered) {
    why = "no DDS participant named 'supervisor' discovered within " +
          seconds_text(std::max(wait, s.inv.discovery_timeout_s)) + " in " + s.domain() +
          " (discovered: " + peers_text(s) +
          "); is servo-supervisor running with this "
          "$SERVO_DDS_DOMAIN?";
  } else {
    why = "the supervisor's participant was discovered, but no status came within " +
          seconds_text(wait) + " of it: " + explain_silence(s, heartbeats);
  }
  return false;
}

int status_watch(Session& s, dds::Reader<SupervisorStatus>& reader,
                 service::ServiceRoster& heartbeats) {
  SupervisorStatus status;
  bool printed = false;      // a block or line is out: separate the next by a blank line
  bool have_status = false;  // `status` holds one received
  auto tick = Clock::now() + kWatchPeriod;
  Clock::time_point last_seen = Clock::now();
  while (!stopped()) {
    if (runtime::wait_for_stop(tick - Clock::now())) break;
    tick += kWatchPeriod;
    const std::string gap = printed ? "\n" : "";
    printed = true;
    if (reader.take_latest(status)) {
      have_status = true;
      last_seen = Clock::now();
      emit(gap + status_block(status));
      continue;
    }
    const double silent = std::chrono::duration<double>(Clock::now() - last_seen).count();
    char head[96];
    std::snprintf(head, sizeof head, "no SupervisorStatus for %.1f s", silent);
    std::string why;
    if (!peer_known(s, "supervisor"))
      why = "no DDS participant named 'supervisor' discovered (yet) in " + s.domain();
    else
      why = explain_silence(s, heartbeats);
    emit(gap + head +
         (have_status ? " (last at cycle " + std::to_string(status.cycle()) + ")" : "") + ": " +
         why + "\n");
  }
  return 0;  // --watch ends on a signal (or a closed stdout), as asked
}

int command_status(Session& s) {
  dds::Reader<SupervisorStatus> reader(*s.participant, dds::topics::kSupervisorStatus,
                                       monitor_qos(16));
  service::ServiceRoster heartbeats(*s.participant, dds::Reliability::kBestEffort);
  if (s.inv.watch) return status_watch(s, reader, heartbeats);
  SupervisorStatus status;
  std::string why;
  if (!first_status(s, reader, heartbeats, status, s.wait(kStatusWait), why)) {
    if (stopped()) return interrupted_status();
    spdlog::error("servoctl status: no SupervisorStatus on {}: {}", dds::topics::kSupervisorStatus,
                  why);
    return 1;
  }
  reader.take_latest(status);
  emit(status_block(status));
  return 0;
}

uint64_t sequence_base() {
  using namespace std::chrono;
  return static_cast<uint64_t>(
      duration_cast<microseconds>(system_clock::now().time_since_epoch()).count());
}

int command_operator(Session& s) {
  const std::string name = command_name(s.inv.command);
  const OperatorGoal goal = goal_of(s.inv.command, s.inv.argument, s.inv.coast);
  const auto& ids = s.system.controllers;
  if (goal.switch_controller &&
      std::find(ids.begin(), ids.end(), goal.controller_id) == ids.end()) {
    SupervisorStatus none;
    spdlog::error("servoctl switch: {} (system file {})", precheck(goal, none, ids).reason,
                  s.system.file);
    return 1;
  }
  dds::Reader<SupervisorStatus> reader(*s.participant, dds::topics::kSupervisorStatus,
                                       monitor_qos(256));
  service::ServiceRoster heartbeats(*s.participant, dds::Reliability::kBestEffort);
  // The supervisor reads with the bus QoS: reliable in lockstep, best effort in real time.
  dds::Writer<OperatorCommand> writer(*s.participant, dds::topics::kOperatorCommand,
                                      service::bus_qos(s.system.mode));
  const double status_wait = s.wait(kStatusWait);
  const double confirm_wait = s.wait(kConfirmWait);

  SupervisorStatus status;
  std::string why;
  if (!first_status(s, reader, heartbeats, status, status_wait, why)) {
    if (stopped()) return interrupted_status();
    spdlog::error("servoctl {}: nothing sent, no SupervisorStatus on {}: {}", name,
                  dds::topics::kSupervisorStatus, why);
    return 1;
  }
  reader.take_latest(status);
  const Precheck check = precheck(goal, status, ids);
  if (check.verdict == Verdict::kAlreadyDone) {
    emit(name + ": " + check.reason + ", nothing sent\n" + status_block(status));
    return 0;
  }
  if (check.verdict == Verdict::kRefused) {
    spdlog::error("servoctl {}: {}; nothing sent", name, check.reason);
    return 1;
  }

  const auto match_deadline = deadline_after(status_wait);
  while (writer.matched_readers() < 1 && !stopped() && Clock::now() < match_deadline)
    writer.wait_for_matched(1, std::min<Clock::duration>(kSlice, match_deadline - Clock::now()));
  if (stopped()) return interrupted_status();
  if (writer.matched_readers() < 1) {
    const bool lockstep = s.system.mode == service::SystemConfig::Mode::kLockstep;
    spdlog::error(
        "servoctl {}: nothing sent, no reader of {} matched within {}; the supervisor "
        "reads it {} in {} mode: does {} name the system it runs?",
        name, dds::topics::kOperatorCommand, seconds_text(status_wait),
        lockstep ? "reliable" : "best effort", lockstep ? "lockstep" : "realtime", s.system.file);
    return 1;
  }

  OperatorCommand command;
  command.action(goal.action);
  command.controller_id(goal.controller_id);
  const uint64_t base = sequence_base();
  const auto confirm_deadline = deadline_after(confirm_wait);
  auto next_send = Clock::now();
  int sends = 0;
  bool heard = false;  // a status arrived after the first send
  while (!stopped()) {
    const auto now = Clock::now();
    if (now >= confirm_deadline) break;
    if (sends < kMaxSends && now >= next_send) {
      command.sequence(base + static_cast<uint64_t>(sends));
      if (!writer.write(command)) {
        spdlog::error("servoctl {}: DDS refused the OperatorCommand", name);
        return 1;
      }
      ++sends;
      next_send = now + kResendInterval;
    }
    auto until = std::min(confirm_deadline, now + kSlice);
    if (sends < kMaxSends) until = std::min(until, next_send);
    SupervisorStatus seen;
    if (!next_status(reader, seen, until)) continue;
    heard = true;
    status = seen;
    if (effect_seen(goal, seen)) {
      emit(name + ": " + describe_effect(goal) + " at cycle " + std::to_string(seen.cycle()) +
           "\n" + status_block(seen));
      return 0;
    }
  }
  if (stopped()) return interrupted_status();
  const std::string sent = "sent " + std::to_string(sends) + " time" + (sends == 1 ? "" : "s");
  if (!heard) {
    spdlog::error("servoctl {}: {}, but no SupervisorStatus arrived in the {} since: {}", name,
                  sent, seconds_text(confirm_wait), explain_silence(s, heartbeats));
    return 1;
  }
  std::string still = "the supervisor is still " + std::string(wire::name_of(status.state())) +
                      " at cycle " + std::to_string(status.cycle()) + ", controller " +
                      status.active_controller().to_string() + " active";
  if (status.state() == SUPERVISOR_FAULT && !status.fault_reason().to_string().empty())
    still += " (" + status.fault_reason().to_string() + ")";
  if (goal.action == OPERATOR_RESET_FAULT) still += "; the fault's cause may still be present";
  spdlog::error("servoctl {}: not confirmed within {} ({}): {}", name, seconds_text(confirm_wait),
                sent, still);
  return 1;
}

template <class T>
int echo_as(Session& s, const std::string& topic) {
  dds::Reader<T> reader(*s.participant, topic, monitor_qos(256));
  const long want = s.inv.count.value_or(-1);
  const bool bounded = s.inv.timeout_s.has_value();
  const auto deadline = bounded ? deadline_after(*s.inv.timeout_s) : Clock::time_point::max();
  T sample;
  long printed = 0;
  while (!stopped() && (want < 0 || printed < want)) {
    const auto now = Clock::now();
    if (now >= deadline) break;
    if (reader.wait_take(sample, std::min<Clock::duration>(kSlice, deadline - now))) {
      if (!emit(to_line(sample) + "\n")) break;
      ++printed;
    }
  }
  if (g_output_broken) return 0;
  if (want >= 0 && printed >= want) return 0;
  if (stopped()) return want < 0 ? 0 : interrupted_status();
  if (want < 0 && printed > 0) return 0;  // --timeout alone: what arrived in that time
  spdlog::error("servoctl echo: {} sample{} on {} within {}{}", printed, printed == 1 ? "" : "s",
                topic, seconds_text(*s.inv.timeout_s),
                want >= 0 ? " (" + std::to_string(want) + " asked)" : std::string());
  return 1;
}

bool known_topic(const std::string& t) {
  namespace topics = dds::topics;
  for (const char* k :
       {topics::kRigState, topics::kDriveCommand, topics::kDisturbanceEstimate, topics::kReference,
        topics::kSupervisorStatus, topics::kOperatorCommand, topics::kServiceStatus})
    if (t == k) return true;
  return !topics::controller_of_output(t).empty();
}

int command_echo(Session& s) {
  namespace topics = dds::topics;
  const std::string& t = s.inv.argument;
  if (t == topics::kRigState) return echo_as<RigState>(s, t);
  if (t == topics::kDriveCommand) return echo_as<DriveCommand>(s, t);
  if (t == topics::kDisturbanceEstimate) return echo_as<DisturbanceEstimate>(s, t);
  if (t == topics::kReference) return echo_as<Reference>(s, t);
  if (t == topics::kSupervisorStatus) return echo_as<SupervisorStatus>(s, t);
  if (t == topics::kOperatorCommand) return echo_as<OperatorCommand>(s, t);
  if (t == topics::kServiceStatus) return echo_as<ServiceStatus>(s, t);
  return echo_as<ControllerOutput>(s, t);  // known_topic() checked the rest
}

int command_list(Session& s) {
  service::ServiceRoster heartbeats(*s.participant, dds::Reliability::kBestEffort);
  const auto expected = s.system.service_names();
  const auto begin = Clock::now();
  // --timeout S: listen at least S; by default, only until every service the
  // system file names has been heard, plus a heartbeat period for the others
  // (launch, recorder). A service not heard yet is waited for up to the
  // discovery bound; one whose DDS participant is discovered but whose first
  // heartbeat has not come (its endpoints still matching: a lost discovery
  // message is repaired only at the next periodic heartbeat, ~3 s) up to
  // kListHeartbeatAfterDiscovery longer. Printing earlier, as the tool did,
  // reported running services as missing.
  const auto listen_until =
      s.inv.timeout_s ? deadline_after(*s.inv.timeout_s) : Clock::time_point::min();
  const double discovery_s =
      s.inv.discovery_timeout_given ? s.inv.discovery_timeout_s : kListDiscoveryWait;
  const auto discovery_deadline =
      begin + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(
                  std::max(s.inv.timeout_s.value_or(0.0), discovery_s)));
  const auto discovered_deadline =
      discovery_deadline + std::chrono::duration_cast<Clock::duration>(
                               std::chrono::duration<double>(kListHeartbeatAfterDiscovery));
  auto unheard = [&] {
    std::vector<std::string> out;
    for (const auto& n : expected)
      if (!heartbeats.find(n)) out.push_back(n);
    return out;
  };
  std::optional<Clock::time_point> all_heard_at;
  while (true) {
    if (!listen(heartbeats, Clock::now() + kSlice)) return interrupted_status();
    const auto now = Clock::now();
    const auto missing = unheard();
    if (missing.empty()) {
      if (!all_heard_at) all_heard_at = now;
      if (now >= std::max(*all_heard_at + kListGrace, listen_until)) break;
      continue;
    }
    if (now < listen_until || now < discovery_deadline) continue;
    const bool some_discovered = std::any_of(missing.begin(), missing.end(),
                                             [&](const auto& n) { return peer_known(s, n); });
    if (!some_discovered || now >= discovered_deadline) break;
  }
  const double waited = std::chrono::duration<double>(Clock::now() - begin).count();
  if (heartbeats.latest().empty()) {
    spdlog::error(
        "servoctl list: no service heartbeat on {} within {} in {} (DDS participants "
        "discovered: {})",
        dds::topics::kServiceStatus, seconds_text(waited), s.domain(), peers_text(s));
    return 1;
  }
  std::vector<ServiceStatus> rows;
  for (const auto& [name, status] : heartbeats.latest()) rows.push_back(status);
  std::string out = service_table(rows);
  std::string absent, silent;
  for (const auto& n : unheard()) {
    std::string& list = peer_known(s, n) ? silent : absent;
    list += (list.empty() ? "" : ", ") + n;
  }
  if (!absent.empty()) out += "not answering (expected by " + s.system.file + "): " + absent + "\n";
  if (!silent.empty())
    out += "discovered, but no heartbeat within " + seconds_text(waited) + " (expected by " +
           s.system.file + "): " + silent + "\n";
  emit(out);
  return 0;
}

}  // namespace

int run_command(const Invocation& inv) {
  if (inv.command == Command::kEcho && !known_topic(inv.argument)) {
    spdlog::error("servoctl echo: unknown topic '{}' (see `servoctl echo --help`)", inv.argument);
    return 2;
  }
  Session s(inv);
  service::DefaultSystem found;
  if (inv.system.empty()) {
    found = service::find_default_system();
    // The installed units' domain is the installed system's: join it as they do.
    if (const auto it = found.environment.find("SERVO_DDS_DOMAIN");
        it != found.environment.end() && std::getenv("SERVO_DDS_DOMAIN") == nullptr)
      setenv("SERVO_DDS_DOMAIN", it->second.c_str(), 0);
  }
  const std::string file = inv.system.empty() ? found.file : inv.system;
  try {
    s.system = service::load_system(file);
  } catch (const std::exception& ex) {
    const bool default_missing = inv.system.empty() && !std::filesystem::exists(file);
    spdlog::error("servoctl: refused system file: {}{}", ex.what(),
                  default_missing ? " (taken from " + found.origin +
                                        "; install the package, run from the source tree, or "
                                        "pass --system FILE)"
                                  : "");
    return 2;
  }
  try {
    dds::ParticipantOptions po = service::participant_options(s.system, "operator", "servoctl");
    s.participant = std::make_unique<dds::Participant>(po);
    switch (inv.command) {
      case Command::kStatus:
        return command_status(s);
      case Command::kArm:
      case Command::kStart:
      case Command::kStop:
      case Command::kDisarm:
      case Command::kReset:
      case Command::kSwitch:
        return command_operator(s);
      case Command::kEcho:
        return command_echo(s);
      case Command::kList:
        return command_list(s);
      case Command::kNone:
      case Command::kHelp:
        break;
    }
    spdlog::error("servoctl: no command");
    return 2;
  } catch (const std::exception& ex) {
    spdlog::error("servoctl {}: {}", command_name(inv.command), ex.what());
    return 1;
  }
}

}  // namespace servo::servoctl
