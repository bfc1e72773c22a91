#!/usr/bin/env bash
# The checks of the Debian package under the real systemd. Runs INSIDE
# /work/shared/tools/systemd-sandbox (run_in_sandbox.sh starts it there):
#
#   inside.sh MODE DEB [MCAP_NODE_DIR]
#
# MODE: verify | start | runs_until_stopped | kill_controller | watchdog | can_node | trace |
#       upgrade | remove | can_families | dma_latency
# Every wait is bounded (poll counts below); only PIDs that systemd reports
# for the servo units are ever signalled.
set -euo pipefail

mode=${1:?mode}
deb=${2:?deb}
node_dir=${3:-}
here=$(cd "$(dirname "$0")" && pwd)
# The deployed default: servo.target (servo-node and the recorder). The checks
# of one process per service switch to servo-processes.target (use_processes).
target=servo.target
system_file=/etc/servo/system/node_deployed.yaml
units=(servo-node servo-recorder)
use_processes() {
  target=servo-processes.target
  system_file=/etc/servo/system/sim_realtime.yaml
  units=(servo-rig-sim servo-observer servo-controller@dsftsc_feso servo-controller@pid
    servo-supervisor servo-recorder)
}
# The same units on one process per service in lockstep: what an admin
# chooses where the machine cannot hold per-process 1 ms real time (this VM:
# docs/deployment.md). A copy of the installed sim_realtime.yaml in lockstep,
# with the lockstep supervisor (5-period watchdog) and 1 s lockstep waits,
# so that a dead process costs seconds, not the 5 s default's minutes. Not
# less: a SIGKILL inside the victim's shared-memory port lock stalls every
# write to that port 1 s (docs/design.md, "A reader killed inside its port's
# lock"),
# and the rig gives the supervisor 4 waits. (One CI run with 0.4 s waits lost
# the rig after the kill; that was the supervisor counting the rig's silence
# from its sample instead of from its own command, since fixed.)
use_lockstep_processes() {
  use_processes
  system_file=/etc/servo/system/sim_processes_lockstep.yaml
  sed -e 's/^mode: realtime/mode: lockstep/' -e 's/^lockstep_timeout_s: .*/lockstep_timeout_s: 1.0/' \
    -e 's#supervisor_realtime.yaml#supervisor.yaml#' /etc/servo/system/sim_realtime.yaml \
    >"$system_file"
  sed -i "s|^SERVO_PROCESS_SYSTEM=.*|SERVO_PROCESS_SYSTEM=$system_file|" /etc/servo/servo.env
}
# WatchdogSec= of the units (deploy/systemd).
watchdog_s=10
t_start=$(date +%s.%N)

now() { date +%s.%N; }
since() { awk -v a="$1" -v b="$(now)" 'BEGIN {printf "%.1f", b - a}'; }
log() { printf '[%6s s] %s\n' "$(since "$t_start")" "$*"; }
fail() {
  echo "FAIL: $*" >&2
  echo "--- systemctl status" >&2
  systemctl --no-pager status 'servo*' 2>&1 | head -80 >&2 || true
  if [[ -f /tmp/watch.log ]]; then
    echo "--- servoctl status --watch (last 5 lines)" >&2
    tail -5 /tmp/watch.log >&2
    grep 'ended with status' /tmp/watch.log | sort | uniq -c >&2 || true
  fi
  echo "--- journal of the servo units (last 60 lines)" >&2
  journalctl --no-pager -q -u 'servo*' -n 60 >&2 || true
  exit 1
}
ctl() { timeout 60 servoctl --system "$system_file" --timeout 10 --discovery-timeout 20 "$@"; }
main_pid() { systemctl show -P MainPID "$1.service"; }
restarts() { systemctl show -P NRestarts "$1.service"; }

install_package() {
  dpkg -i "$deb" >/tmp/dpkg-install.log 2>&1 || { cat /tmp/dpkg-install.log >&2; fail "dpkg -i"; }
  log "installed $(dpkg-query -W -f='${Package} ${Version}' servo)"
}

# What an admin does for a long run: the sine experiment for 10 minutes
# instead of 10 s, chosen in servo.env. The tests of restarts and traces
# need the system running for longer than the default's 10 s.
use_long_sine() {
  sed 's/^duration_s: .*/duration_s: 600/' /etc/servo/experiments/sine.yaml \
    >/etc/servo/experiments/sine_long.yaml
  sed -i 's|^SERVO_EXPERIMENT=.*|SERVO_EXPERIMENT=/etc/servo/experiments/sine_long.yaml|' \
    /etc/servo/servo.env
}

# Starts $target and waits (at most $1 s) until every unit is active.
start_system() {
  local limit=${1:-20} t0
  t0=$(now)
  systemctl start --no-block "$target"
  local inactive=()
  while awk -v e="$(since "$t0")" -v l="$limit" 'BEGIN {exit !(e <= l)}'; do
    inactive=()
    for u in "${units[@]}"; do
      [[ $(systemctl is-active "$u.service") == active ]] || inactive+=("$u")
    done
    if ((${#inactive[@]} == 0)); then
      local elapsed
      elapsed=$(since "$t0")
      awk -v e="$elapsed" -v l="$limit" 'BEGIN {exit !(e <= l)}' ||
        fail "every unit active only $elapsed s after the start (limit $limit s)"
      log "every unit active $elapsed s after systemctl start $target"
      return 0
    fi
    sleep 0.2
  done
  fail "not active ${limit} s after the start: ${inactive[*]}"
}

# systemctl stop $target returns once the target is stopped; the units
# it takes down (PartOf=) stop after it: waits for them, at most 70 s (the
# recorder's TimeoutStopSec=60 and a margin).
stop_system() {
  systemctl stop "$target"
  for _ in $(seq 1 350); do
    local running=()
    for u in "${units[@]}"; do
      systemctl is-active --quiet "$u.service" && running+=("$u")
      [[ $(systemctl is-active "$u.service") == deactivating ]] && running+=("$u")
    done
    ((${#running[@]} == 0)) && return 0
    sleep 0.2
  done
  fail "still running 70 s after systemctl stop $target: ${running[*]}"
}

# One `servoctl status --watch` for the whole test (a servoctl a poll would
# pay DDS discovery each time, seconds on a loaded machine): the newest
# status block it printed is the supervisor's state.
watch_pid=""
# A watcher that ends (it should not) is started again, and says so in the log.
start_watch() {
  (
    child=""
    trap '[[ -z $child ]] || kill "$child" 2>/dev/null; exit 0' TERM
    while :; do
      servoctl --system "$system_file" status --watch >>/tmp/watch.log 2>&1 &
      child=$!
      rc=0
      wait "$child" || rc=$?
      echo "(servoctl status --watch ended with status $rc; started again)" >>/tmp/watch.log
      sleep 0.5
    done
  ) &
  watch_pid=$!
  trap '[[ -z $watch_pid ]] || kill "$watch_pid" 2>/dev/null || true' EXIT
}
status() {
  awk '/^supervisor status at cycle/ {block = ""; on = 1}
       on && /^$/ {on = 0}
       on {block = block $0 "\n"}
       END {printf "%s", block}' /tmp/watch.log
}
field() { status | sed -n "s/^  $1  *//p" | head -1; }
cycle() { status | sed -n 's/^supervisor status at cycle \([0-9]*\).*/\1/p'; }
# The newest cycle, then again 1.5 s later: fails with "the cycle does not
# advance $1" unless it moved; leaves them in $c1 and $c2.
cycle_advances() {
  c1=$(cycle)
  sleep 1.5
  c2=$(cycle)
  ((c2 > c1)) || fail "the cycle does not advance${1:+ $1} ($c1 -> $c2)"
}

# Waits (at most $2 s) until field $1 of the newest status matches $3.
wait_field() {
  local name=$1 limit=$2 want=$3 value=""
  for _ in $(seq 1 $((limit * 5))); do
    value=$(field "$name")
    [[ $value =~ $want ]] && return 0
    sleep 0.2
  done
  fail "'$name' is '$value' after $limit s, wanted /$want/ (newest status: $(status))"
}

# Makes sure the supervisor is RUNNING: the installed default waits for an
# operator (arm, then start); a fault is reset first, with its reason shown.
ensure_running() {
  wait_field state 20 '^(IDLE|ARMED|RUNNING|FAULT)$'
  local state
  state=$(field state)
  if [[ $state == FAULT ]]; then
    log "supervisor in FAULT before the test: $(field 'fault reason'); servoctl reset"
    ctl reset >/dev/null || fail "servoctl reset"
    state=IDLE
  fi
  if [[ $state == IDLE ]]; then
    ctl arm >/dev/null || fail "servoctl arm"
    ctl start >/dev/null || fail "servoctl start"
  fi
  wait_field state 5 '^RUNNING$'
  log "supervisor RUNNING, active controller $(field 'active controller')"
}

# A service is up in systemd's eyes and by its heartbeat: the unit is
# active, and its STATUS= (sent by the heartbeat thread) says ready with a
# cycle that advances (at most $2 s).
wait_service_ready() {
  local unit=$1 limit=$2 text="" first=""
  for _ in $(seq 1 $((limit * 5))); do
    text=$(systemctl show -P StatusText "$unit.service")
    if [[ $(systemctl is-active "$unit.service") == active && $text =~ ready,\ cycle\ ([0-9]+) ]]; then
      [[ -z $first ]] && first=${BASH_REMATCH[1]}
      ((BASH_REMATCH[1] > first)) && return 0
    fi
    sleep 0.2
  done
  fail "$unit not ready and cycling after $limit s (status '$text')"
}

wait_restarts() {
  local unit=$1 want=$2 limit=$3
  for _ in $(seq 1 $((limit * 5))); do
    [[ $(restarts "$unit") -ge $want && $(systemctl is-active "$unit.service") == active ]] &&
      return 0
    sleep 0.2
  done
  fail "$unit: NRestarts=$(restarts "$unit"), $(systemctl is-active "$unit.service") after $limit s"
}

check_verify() {
  install_package
  local security_units=()
  local out
  out=$(cd /lib/systemd/system && systemd-analyze verify servo.target servo-processes.target \
    servo-rig-sim.service \
    servo-observer.service servo-controller@pid.service servo-supervisor.service \
    servo-recorder.service servo-foxglove.service servo-can0.service \
    $(ls servo-node.service servo-can-bridge.service 2>/dev/null) 2>&1) ||
    fail "systemd-analyze verify failed: $out"
  # Lines about units that are not ours come from the machine's own units.
  local ours
  ours=$(grep -i 'servo' <<<"$out" || true)
  [[ -z $ours ]] || fail "systemd-analyze verify complains: $ours"
  log "systemd-analyze verify: clean"
  # The units of programs this build does not have yet (servo-node,
  # servo-can-bridge): verified from the source tree with a stand-in program.
  local src=$here/../../deploy/systemd staged=/run/servo-verify
  mkdir -p "$staged"
  for f in "$src"/*.service; do
    local name=${f##*/}
    [[ -e /lib/systemd/system/$name ]] && continue
    sed 's|^ExecStart=/usr/bin/[^ ]*|ExecStart=/bin/sleep|' "$f" >"$staged/$name"
    out=$(systemd-analyze verify "$staged/$name" 2>&1) || fail "systemd-analyze verify $name: $out"
    ours=$(grep -i 'servo' <<<"$out" || true)
    [[ -z $ours ]] || fail "systemd-analyze verify $name complains: $ours"
    log "systemd-analyze verify $name (not built here, ExecStart stood in): clean"
    security_units+=("$staged/$name")
  done
  echo "exposure per unit (systemd-analyze security):"
  for u in servo-rig-sim servo-observer servo-controller@pid servo-supervisor servo-recorder \
    servo-foxglove \
    $(cd /lib/systemd/system && ls servo-node.service servo-can-bridge.service 2>/dev/null | sed 's/.service$//') \
    "${security_units[@]}"; do
    local line args=("$u.service")
    [[ $u == /* ]] && args=(--offline=yes "$u")
    line=$(systemd-analyze security --no-pager "${args[@]}" | tail -1)
    echo "  $u: $line"
    echo "  $u: remaining exposures:"
    systemd-analyze security --no-pager "${args[@]}" | awk '$1 == "✗" {print "     " $0}' | head -40
    local score
    score=$(sed -n 's/.*exposure level for .*: \([0-9.]*\) .*/\1/p' <<<"$line")
    [[ -n $score ]] || fail "no exposure level for $u: $line"
    # "OK" is below 5.0 (systemd-analyze's scale: 10 UNSAFE ... 0 SAFE).
    awk -v s="$score" 'BEGIN {exit !(s < 5.0)}' || fail "$u is rated $line"
  done
}

check_start() {
  install_package
  start_system 20
  start_watch
  ensure_running
  status
  # STATUS= from each service's heartbeat, as systemctl status shows it.
  for u in "${units[@]}"; do
    local text
    text=$(systemctl show -P StatusText "$u.service")
    log "$u: STATUS=\"$text\""
    [[ $text == *ready* ]] || fail "$u: STATUS= does not say ready: '$text'"
  done
  # The system runs the experiment servo.env names.
  grep -q '^SERVO_EXPERIMENT=/etc/servo/experiments/sine.yaml' /etc/servo/servo.env ||
    fail "servo.env does not choose the sine experiment"
  [[ -n $(journalctl --no-pager -q -u servo-recorder -g 'recording sine') ]] ||
    fail "the recorder does not say it records the sine experiment"
  # The cycle advances.
  local c1 c2
  cycle_advances
  log "cycle $c1 -> $c2 in ~1.5 s"

  local lines
  lines=$(journalctl --no-pager -q -u servo-node -p info -o cat | wc -l)
  ((lines > 0)) || fail "journalctl -u servo-node -p info shows nothing"
  log "journalctl -u servo-node -p info: $lines lines, e.g.:"
  journalctl --no-pager -q -u servo-node -p info -n 3
  # spdlog's systemd sink: native journal protocol, the program's identifier.
  # Its own lines (not systemd's about it): the native protocol
  # (_TRANSPORT=journal) with SYSLOG_IDENTIFIER=the program, not stdout.
  for u in servo-recorder servo-node; do
    local json native streamed
    json=$(journalctl --no-pager -q -u "$u" -o json _SYSTEMD_UNIT="$u.service")
    native=$(grep '"_TRANSPORT":"journal"' <<<"$json" | grep -c "\"SYSLOG_IDENTIFIER\":\"$u\"" || true)
    streamed=$(grep -c '"_TRANSPORT":"stdout"' <<<"$json" || true)
    log "$u: $native lines through spdlog's systemd sink, $streamed through stdout"
    ((native > 0 && streamed == 0)) || fail "$u does not log through spdlog's systemd sink"
  done

  local ipc_lock=0 bounding
  bounding=$(awk '/^CapBnd/ {print $2}' /proc/1/status)
  ((0x$bounding & (1 << 14))) && ipc_lock=1  # CAP_IPC_LOCK
  for u in "${units[@]}"; do
    local pid user fifo=0 threads=0 locked
    pid=$(main_pid "$u")
    user=$(ps -o user= -p "$pid")
    [[ $user == servo ]] || fail "$u (pid $pid) runs as '$user', not servo"
    for t in /proc/"$pid"/task/*; do
      threads=$((threads + 1))
      [[ $(chrt -p "${t##*/}" 2>/dev/null) == *SCHED_FIFO* ]] && fifo=$((fifo + 1))
    done
    locked=$(awk '/VmLck/ {print $2 " " $3}' /proc/"$pid"/status)
    log "$u: pid $pid user $user, $fifo of $threads threads SCHED_FIFO, VmLck $locked"
    ((fifo > 0)) || fail "$u has no SCHED_FIFO thread"
    if ((ipc_lock)) && [[ $u != servo-recorder ]]; then
      [[ ${locked%% *} -gt 8192 ]] || fail "$u: memory not locked (VmLck $locked)"
    fi
  done
  ((ipc_lock)) || log "this container has no CAP_IPC_LOCK (systemd-nspawn's default): mlockall is not checked"
}

check_runs_until_stopped() {
  install_package
  start_system 20
  start_watch
  wait_field state 20 '^(IDLE|ARMED|RUNNING|FAULT)$'
  local state
  state=$(field state)
  [[ $state == IDLE ]] || fail "the installed default should wait for an operator (IDLE), is '$state'"
  ctl arm >/dev/null || fail "servoctl arm"
  ctl start >/dev/null || fail "servoctl start"
  wait_field state 5 RUNNING
  log "armed and started by the operator"
  # The sine experiment lasts 10 s: its end takes the supervisor back to IDLE,
  # and nothing exits.
  wait_field state 25 IDLE
  log "the experiment ended: IDLE"
  sleep 3
  for u in "${units[@]}"; do
    [[ $(systemctl is-active "$u.service") == active ]] || fail "$u is not active after the run"
    [[ $(restarts "$u") == 0 ]] || fail "$u restarted ($(restarts "$u"))"
  done
  local c1 c2
  cycle_advances "after the run"
  log "every unit still active after the run, the clock runs (cycle $c1 -> $c2)"
}

check_kill_controller() {
  install_package
  use_lockstep_processes
  use_long_sine
  start_system 20
  start_watch
  ensure_running
  [[ $(field 'active controller') == dsftsc_feso ]] || fail "dsftsc_feso is not active"
  local pid t0
  pid=$(main_pid servo-controller@dsftsc_feso)
  t0=$(now)
  kill -KILL "$pid"
  log "kill -9 $pid (servo-controller@dsftsc_feso, active)"
  wait_field 'active controller' 15 '^pid$'
  log "the supervisor fell back to pid $(since "$t0") s after the kill:" \
    "$(journalctl --no-pager -q -o cat -u servo-supervisor -g 'switch at cycle' | tail -1)"
  wait_restarts servo-controller@dsftsc_feso 1 30
  [[ $(restarts servo-controller@dsftsc_feso) == 1 ]] || fail "NRestarts is not 1"
  log "systemd restarted it (NRestarts=1, active) $(since "$t0") s after the kill"
  wait_service_ready servo-controller@dsftsc_feso 20
  log "controller/dsftsc_feso rejoined (ready) $(since "$t0") s after the kill"
  [[ $(field 'active controller') == pid ]] || fail "the restarted controller took over unasked"
  ctl switch dsftsc_feso || fail "servoctl switch dsftsc_feso"
  wait_field 'active controller' 5 '^dsftsc_feso$'
  wait_field state 2 RUNNING
  local c1 c2
  cycle_advances "after the switch back"
  log "servoctl switch dsftsc_feso: active again, cycle $c1 -> $c2"
  status
}

# servo-node hosting the CAN drive bridge (can_node_deployed.yaml, its
# simulated drive a process of its own in the node's cgroup) under systemd:
# it runs, and killed, it is restarted with a drive of its own on a new
# private bus; the killed node's drive goes with its cgroup, and its bus
# file too.
# The drive: the child of the node's main PID (as systemd reports it).
drive_of_node() {
  local main
  main=$(main_pid servo-node)
  [[ $main =~ ^[1-9][0-9]*$ ]] || return 0
  ps -o pid=,comm= --ppid "$main" | awk '$2 ~ /^servo-can-drive/ {print $1}'
}
buses() { ls /dev/shm 2>/dev/null | grep -c '^servo-vbus-' || true; }
check_can_node() {
  install_package
  system_file=/etc/servo/system/can_node_deployed.yaml
  sed -i "s|^SERVO_SYSTEM=.*|SERVO_SYSTEM=$system_file|" /etc/servo/servo.env
  use_long_sine
  start_system 20
  start_watch
  ensure_running
  local drive user
  drive=$(drive_of_node)
  [[ $drive =~ ^[0-9]+$ ]] || fail "no single simulated drive in servo-node's cgroup: '$drive'"
  user=$(ps -o user= -p "$drive")
  [[ $user == servo ]] || fail "the simulated drive runs as '$user', not servo"
  log "the simulated drive: pid $drive, user $user, servo-node's child; $(buses) bus file(s)"
  journalctl --no-pager -q -u servo-node -g 'configured and started' -o cat | tail -1
  local c1 c2
  cycle_advances
  log "cycle $c1 -> $c2 in ~1.5 s over the CAN bus"

  local pid t0
  pid=$(main_pid servo-node)
  t0=$(now)
  kill -KILL "$pid"
  log "kill -9 $pid (servo-node)"
  wait_restarts servo-node 1 30
  log "systemd restarted servo-node $(since "$t0") s after the kill"
  wait_service_ready servo-node 30
  # Its supervisor restarted with it: never back with authority by itself.
  wait_field state 20 '^IDLE$'
  log "the restarted node's supervisor waits for the operator: IDLE"
  ! kill -0 "$drive" 2>/dev/null || fail "the killed node's drive $drive is still alive"
  local again
  again=$(drive_of_node)
  [[ $again =~ ^[0-9]+$ && $again != "$drive" ]] || fail "no new simulated drive: '$again'"
  [[ $(buses) == 1 ]] || fail "$(buses) bus files in /dev/shm, 1 expected: $(ls /dev/shm)"
  log "a new drive (pid $again) on a new bus; the old drive and its bus gone"
  ensure_running
  cycle_advances "after the restart"
  log "armed and started again: cycle $c1 -> $c2"
}

# The hung service: servo-node in the deployed system (it hosts the rig and
# the supervisor: back from its restart it waits for the operator).
check_watchdog() {
  install_package
  local victim=${units[0]}
  use_long_sine
  start_system 20
  start_watch
  ensure_running
  local pid t0 fired=""
  pid=$(main_pid "$victim")
  t0=$(now)
  kill -STOP "$pid"
  log "kill -STOP $pid ($victim)"
  # When systemd logged the timeout (the journal's timestamp, not when this
  # loop, slowed by the load, saw it).
  for _ in $(seq 1 150); do
    local entry
    entry=$(journalctl --no-pager -q -u "$victim" -g 'Watchdog timeout' -o json -n 1 || true)
    if [[ $entry =~ \"__REALTIME_TIMESTAMP\":\"([0-9]+)\" ]]; then
      fired=$(awk -v ts="${BASH_REMATCH[1]}" -v a="$t0" 'BEGIN {printf "%.1f", ts / 1e6 - a}')
      break
    fi
    sleep 0.2
  done
  [[ -n $fired ]] || fail "no watchdog timeout 30 s after kill -STOP"
  log "watchdog fired $fired s after the stop (WatchdogSec=$watchdog_s)"
  awk -v f="$fired" -v w="$watchdog_s" 'BEGIN {exit !(f <= w + 1)}' || fail "the watchdog took $fired s"
  wait_restarts "$victim" 1 30
  log "$victim restarted (NRestarts=$(restarts "$victim")) $(since "$t0") s after the stop"
  wait_service_ready "$victim" 20
  local state reason
  if [[ $victim == servo-node ]]; then
    # Its supervisor restarted with it: never back with authority by itself.
    wait_field state 20 '^IDLE$'
    log "the restarted node's supervisor waits for the operator: IDLE"
  fi
  state=$(field state)
  reason=$(field 'fault reason')
  log "supervisor: $state, fault reason '$reason'"
  case $state in
    FAULT) [[ $reason == *rig* ]] || fail "safe stop without the rig in its reason: '$reason'" ;;
    RUNNING | IDLE) ;;
    *) fail "the supervisor is '$state'" ;;
  esac
  # Only the hung service was restarted: the others waited for it.
  for u in "${units[@]}"; do
    [[ $u == "$victim" ]] && continue
    [[ $(restarts "$u") == 0 ]] || fail "$u was restarted too ($(restarts "$u")): its watchdog fired while it waited for the rig"
    [[ $(systemctl is-active "$u.service") == active ]] || fail "$u is not active"
  done
  log "every other unit stayed up"
}

check_trace() {
  [[ -f $node_dir/check_trace.mjs && -d $node_dir/node_modules ]] ||
    fail "Foxglove's readers are not set up in '$node_dir' (the mcap_node.setup test)"
  install_package
  use_long_sine
  start_system 20
  start_watch
  ensure_running
  sleep 3
  local first
  first=$(ls /var/lib/servo/traces/*.mcap)
  [[ $(wc -l <<<"$first") == 1 ]] || fail "expected one trace, found: $first"
  # One file per start, named by the second it started.
  sleep 1
  systemctl restart servo-recorder
  log "systemctl restart servo-recorder"
  sleep 3
  local all
  all=$(ls /var/lib/servo/traces/*.mcap)
  [[ $(wc -l <<<"$all") == 2 ]] || fail "expected two traces after the restart, found: $all"
  stop_system
  log "systemctl stop $target: every unit stopped"
  # A recorder that closes its file renames run_<start>_000.mcap (its first
  # part) to run_<start>.mcap.
  all=$(ls /var/lib/servo/traces/*.mcap)
  [[ $(wc -l <<<"$all") == 2 ]] || fail "expected two traces after the stop, found: $all"
  for f in $all; do
    node "$node_dir/check_trace.mjs" "$f" >/tmp/summary.json 2>/tmp/check.err ||
      fail "Foxglove's readers reject $f: $(cat /tmp/check.err)"
    grep -q '"ok": true' /tmp/summary.json || fail "no ok summary for $f"
    log "$f ($(stat -c %s "$f") bytes, owner $(stat -c %U "$f")): Foxglove's readers open it with its summary"
    echo "    $(tr -d '\n ' </tmp/summary.json | cut -c1-400)"
  done
}

# What a remove and a purge may leave: the places a package and its
# maintainer scripts write to (files with owner, mode, size; the account
# files by content; their backups and lock are shadow-utils' own). The
# package's own paths are checked one by one besides.
snapshot() {
  # /var/lib: its entries, and /var/lib/servo whole (the machine's own
  # daemons, e.g. PostgreSQL, write in their directories meanwhile).
  find /var/lib -mindepth 1 -maxdepth 1 -printf '%p %u:%g %m %y\n' | sort
  find /var/lib/servo -printf '%p %u:%g %m %y %s\n' 2>/dev/null | sort || true
  find /etc /lib/systemd /usr/lib/systemd /usr/lib/sysusers.d /usr/bin /usr/share/servo \
    /usr/share/doc/servo -xdev \
    \( -path /etc/.pwd.lock \
    -o -regex '/etc/\(passwd\|group\|shadow\|gshadow\|subuid\|subgid\)-' \) \
    -prune -o -type f -printf '%p %u:%g %m %s\n' -o -printf '%p %u:%g %m %y\n' 2>/dev/null |
    sort || true
  md5sum /etc/passwd /etc/group /etc/shadow /etc/gshadow
}

run_once() {
  install_package
  start_system 20
  sleep 2
  stop_system
}

check_remove() {
  snapshot >/tmp/before
  local package_files
  run_once
  package_files=$(dpkg -L servo | while read -r f; do [[ -f $f ]] && echo "$f"; done | grep -v '^/etc/')
  local traces
  traces=$(ls /var/lib/servo/traces/)
  [[ -n $traces ]] || fail "no trace recorded"
  dpkg -r servo >/tmp/dpkg-remove.log 2>&1 || { cat /tmp/dpkg-remove.log; fail "dpkg -r"; }
  for f in $package_files; do
    [[ ! -e $f ]] || fail "dpkg -r left $f"
  done
  [[ -f /etc/servo/servo.env && -f $system_file ]] || fail "dpkg -r removed the conffiles"
  [[ $(ls /var/lib/servo/traces/) == "$traces" ]] ||
    fail "dpkg -r touched the traces: before '$traces', after '$(ls /var/lib/servo/traces/)'"
  [[ -z $(systemctl list-units --all --no-legend 'servo*' | grep -v 'not-found') ]] ||
    fail "units still loaded after dpkg -r: $(systemctl list-units --all --no-legend 'servo*')"
  ! pgrep -u servo >/dev/null || fail "servo processes after dpkg -r"
  log "dpkg -r: programs and units gone, conffiles and traces kept"
  dpkg --purge servo >/tmp/dpkg-purge.log 2>&1 || { cat /tmp/dpkg-purge.log; fail "dpkg --purge"; }
  ! getent passwd servo >/dev/null || fail "the servo user survived the purge"
  snapshot >/tmp/after
  diff /tmp/before /tmp/after >/tmp/diff || fail "the purge left the machine changed: $(cat /tmp/diff)"
  log "dpkg --purge: the machine is as it was (files, owners, modes, sizes, accounts)"

  # The admin keeps the traces: KEEP in the traces directory.
  run_once
  touch /var/lib/servo/traces/KEEP
  traces=$(ls /var/lib/servo/traces/)
  dpkg --purge servo >/tmp/dpkg-purge.log 2>&1 || { cat /tmp/dpkg-purge.log; fail "dpkg --purge"; }
  [[ $(ls /var/lib/servo/traces/) == "$traces" ]] || fail "the purge did not keep the traces"
  snapshot >/tmp/after
  diff /tmp/before /tmp/after | grep '^[<>]' >/tmp/diff || true
  if grep -v '^> /var/lib/servo' /tmp/diff | grep -q .; then
    fail "the purge with KEEP changed more than the kept traces: $(cat /tmp/diff)"
  fi
  grep -q '^> /var/lib/servo/traces/run_.*mcap root:root' /tmp/diff || fail "kept traces not handed to root: $(cat /tmp/diff)"
  log "dpkg --purge with KEEP: only /var/lib/servo/traces stays ($(wc -l <<<"$traces") files, owned by root)"
}

# An upgrade (here the same package again: dpkg runs the same maintainer
# scripts with the installed version as $2) keeps an admin's edit of a
# conffile and restarts the running system on the new binaries.
check_upgrade() {
  install_package
  use_long_sine
  echo "# edited by the admin" >>/etc/servo/servo.env  # (use_long_sine edited it too)
  start_system 20
  local before after
  before=$(for u in "${units[@]}"; do main_pid "$u"; done | tr '\n' ' ')
  dpkg -i "$deb" >/tmp/dpkg-upgrade.log 2>&1 || { cat /tmp/dpkg-upgrade.log >&2; fail "dpkg -i over the installed package"; }
  grep -q '^# edited by the admin$' /etc/servo/servo.env || fail "the upgrade replaced the edited servo.env"
  log "upgrade: the admin's edit of servo.env kept"
  for _ in $(seq 1 100); do
    local inactive=()
    for u in "${units[@]}"; do
      [[ $(systemctl is-active "$u.service") == active ]] || inactive+=("$u")
    done
    ((${#inactive[@]} == 0)) && break
    sleep 0.2
  done
  ((${#inactive[@]} == 0)) || fail "not active 20 s after the upgrade: ${inactive[*]}"
  after=$(for u in "${units[@]}"; do main_pid "$u"; done | tr '\n' ' ')
  log "main PIDs before the upgrade: $before, after: $after"
  for pid in $before; do
    [[ " $after " != *" $pid "* ]] || fail "pid $pid was not restarted by the upgrade"
  done
  log "upgrade: every unit restarted on the installed binaries and active"
}

# The units a CAN rig needs (issue 20): servo-node may open AF_CAN sockets
# (its rig can be the CAN drive rig on socketcan:IF), as servo-can-bridge;
# servo-can0.service (can0 up at the drive's bitrate) is installed and not
# enabled; the networkd alternative parses cleanly. On this kernel
# socket(AF_CAN) fails whatever the unit allows: the property is the check.
check_can_families() {
  install_package
  for u in servo-node servo-can-bridge; do
    local families
    families=$(systemctl show -P RestrictAddressFamilies "$u.service")
    log "$u.service: RestrictAddressFamilies=$families"
    [[ " $families " == *" AF_CAN "* ]] || fail "$u.service does not allow AF_CAN: '$families'"
  done
  local enabled
  enabled=$(systemctl is-enabled servo-can0.service || true)
  [[ $enabled == disabled ]] || fail "servo-can0.service is '$enabled', not installed and disabled"
  log "servo-can0.service: $enabled; ExecStart: $(systemctl show -P ExecStart servo-can0.service |
    grep -o 'argv\[\][^;]*' | tr '\n' ' ')"
  local network=/usr/share/servo/network/80-servo-can0.network
  [[ -f $network ]] || fail "no $network in the package"
  [[ ! -e /lib/systemd/network/80-servo-can0.network ]] || fail "the .network file is active as installed"
  # systemd-networkd reads it as an admin installs it: it complains (the
  # file's name in its log) about a key or section it does not know.
  cp "$network" /etc/systemd/network/
  systemctl restart systemd-networkd || fail "systemd-networkd does not start"
  local complaints
  complaints=$(journalctl --no-pager -q -u systemd-networkd -g '80-servo-can0' -o cat || true)
  [[ -z $complaints ]] || fail "systemd-networkd complains about $network: $complaints"
  log "systemd-networkd reads $network without a complaint"
}

# servo-node under its unit (the installed default, node_deployed.yaml:
# realtime.cpu_dma_latency_us: 0) holds /dev/cpu_dma_latency open while it
# runs. This container has no such node and no udev: it gets the node the
# host's kernel has (misc 10:259) with the group and mode the package's udev
# rule gives it at boot. (The container does not enforce device cgroups, so
# DeviceAllow= is not what this checks: the bind into the private /dev and
# the servo user's access are.)
check_dma_latency() {
  install_package
  local rule=/lib/udev/rules.d/60-servo-cpu-dma-latency.rules group mode
  [[ -f $rule ]] || fail "no $rule in the package"
  group=$(sed -n 's/.*GROUP="\([^"]*\)".*/\1/p' "$rule")
  mode=$(sed -n 's/.*MODE="\([^"]*\)".*/\1/p' "$rule")
  [[ $group == servo && -n $mode ]] || fail "$rule: GROUP '$group', MODE '$mode'"
  rm -f /dev/cpu_dma_latency
  mknod -m "$mode" /dev/cpu_dma_latency c 10 259
  chgrp "$group" /dev/cpu_dma_latency
  log "/dev/cpu_dma_latency as the udev rule leaves it: $(stat -c '%A %U:%G' /dev/cpu_dma_latency)"
  start_system 20
  local pid held="" fd
  pid=$(main_pid servo-node)
  for _ in $(seq 1 50); do
    for fd in /proc/"$pid"/fd/*; do
      [[ $(readlink "$fd" 2>/dev/null) == /dev/cpu_dma_latency ]] && held=$fd
    done
    [[ -n $held ]] && break
    sleep 0.2
  done
  [[ -n $held ]] || fail "servo-node (pid $pid) does not hold /dev/cpu_dma_latency: $(ls -l /proc/"$pid"/fd)"
  log "servo-node (pid $pid, user $(ps -o user= -p "$pid")): $held -> $(readlink "$held")"
  local said
  said=$(journalctl --no-pager -q -u servo-node -o cat -g 'cpu_dma_latency' || true)
  log "its log: $said"
  [[ $said == *"holding /dev/cpu_dma_latency at 0 us"* ]] || fail "servo-node does not say it holds it at 0 us"
  # The request ends with the process: stopped, nothing holds the device.
  stop_system
  for fd in /proc/[0-9]*/fd/*; do
    [[ $(readlink "$fd" 2>/dev/null) == /dev/cpu_dma_latency ]] && fail "$fd still holds it after the stop"
  done
  log "stopped: no process holds /dev/cpu_dma_latency"
}

case $mode in
  verify) check_verify ;;
  start) check_start ;;
  runs_until_stopped) check_runs_until_stopped ;;
  kill_controller) check_kill_controller ;;
  watchdog) check_watchdog ;;
  can_node) check_can_node ;;
  trace) check_trace ;;
  remove) check_remove ;;
  upgrade) check_upgrade ;;
  can_families) check_can_families ;;
  dma_latency) check_dma_latency ;;
  *) fail "unknown mode $mode" ;;
esac
log "PASS $mode"
