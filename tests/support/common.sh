# The tests' shell library, sourced first by every test script (directly, or
# through its area's common.sh):
#   source "$(dirname "$0")/../support/common.sh"
# It gives strict mode, the checkout as the working directory, a scratch
# directory, the processes this test started (by PID, and only those) ended
# on exit, and fail/wait helpers. A script that needs the DDS domain checks
# it too: : "${SERVO_DDS_DOMAIN:?}".
set -euo pipefail
: "${SERVO_BIN:?}" "${SERVO_SOURCE:?}"
cd "$SERVO_SOURCE"
scratch=$(mktemp -d /tmp/servo-test.XXXXXX)
# PIDs of the background processes this test started: add each with
# started+=($!). Drop them (started=()) once the test has waited for them,
# so that the clean-up never signals a reused PID.
started=()
# Commands run at exit, before the scratch directory goes.
cleanup_hooks=()

# start_logged NAME COMMAND...: COMMAND in the background, its output in
# $scratch/NAME.log, its PID added to started (and in $!).
start_logged() {
  local name=$1
  shift
  "$@" >"$scratch/$name.log" 2>&1 &
  started+=($!)
}

# stop_started: SIGTERM to every started process, 5 s for a clean exit, then
# SIGKILL; reaped, and the list emptied.
stop_started() {
  local p alive
  for p in "${started[@]}"; do kill -TERM "$p" 2>/dev/null || true; done
  for _ in $(seq 1 50); do
    alive=0
    for p in "${started[@]}"; do kill -0 "$p" 2>/dev/null && alive=1; done
    [ $alive = 0 ] && break
    sleep 0.1
  done
  for p in "${started[@]}"; do kill -KILL "$p" 2>/dev/null || true; done
  for p in "${started[@]}"; do wait "$p" 2>/dev/null || true; done
  started=()
}
cleanup() {
  [ ${#started[@]} -eq 0 ] || stop_started
  local hook
  for hook in "${cleanup_hooks[@]}"; do $hook || true; done
  rm -rf "$scratch"
}
trap cleanup EXIT

# show_logs: the end of each log in the scratch directory (*.log, *.out).
show_logs() {
  local f
  for f in "$scratch"/*.log "$scratch"/*.out; do
    [ -e "$f" ] || continue
    echo "--- $(basename "$f")"
    tail -n 20 "$f"
  done
}
# fail MESSAGE: the message and the logs on stderr, exit 1.
fail() {
  echo "FAIL: $*" >&2
  show_logs >&2
  exit 1
}

# wait_exit PID SECONDS: bounded wait for a process this test started to end
# (0 when it has, 1 when it still runs after SECONDS).
wait_exit() {
  local pid="$1" limit="$2"
  for _ in $(seq 1 $((limit * 10))); do
    kill -0 "$pid" 2>/dev/null || return 0
    sleep 0.1
  done
  return 1
}

# stop_cleanly PID NAME SECONDS: SIGTERM to a process this test started, a
# bounded wait for it to end, and its exit status 0.
stop_cleanly() {
  kill -TERM "$1"
  wait_exit "$1" "$3" || fail "$2 still runs $3 s after SIGTERM"
  wait "$1" || fail "$2 exited with $?"
}

# expect_refusal_of PROGRAM REASON ARGS...: PROGRAM ARGS exits with status 2
# (bounded to 60 s) and its output contains REASON (fixed string).
expect_refusal_of() {
  local program="$1" reason="$2" status=0
  shift 2
  timeout 60 "$program" "$@" >"$scratch/refusal.out" 2>&1 || status=$?
  ((status == 2)) || fail "'$*' exited with $status, not 2"
  grep -qF -- "$reason" "$scratch/refusal.out" || fail "'$*': no '$reason'"
  echo "refused: $* ($reason)"
}

# two_hosts NS_A DEV_A ADDRESS_A NS_B DEV_B ADDRESS_B: two network namespaces of
# the test's own (root), joined by a veth pair (DEV_A in NS_A, DEV_B in NS_B),
# each with its address/24, loopback up and IPv6 off (no router solicitations
# or MLD: only the test's traffic on the pair); removed at exit, always.
two_hosts() {
  local a=$1 dev_a=$2 address_a=$3 b=$4 dev_b=$5 address_b=$6
  two_hosts_namespaces+=("$a" "$b")
  ip netns add "$a"
  ip netns add "$b"
  ip link add "$dev_a" type veth peer name "$dev_b"
  ip link set "$dev_a" netns "$a"
  ip link set "$dev_b" netns "$b"
  local host ns dev address
  for host in "$a:$dev_a:$address_a" "$b:$dev_b:$address_b"; do
    IFS=: read -r ns dev address <<< "$host"
    ip netns exec "$ns" sysctl -qw net.ipv6.conf.all.disable_ipv6=1 net.ipv6.conf.default.disable_ipv6=1
    ip -n "$ns" addr add "$address/24" dev "$dev"
    ip -n "$ns" link set "$dev" up
    ip -n "$ns" link set lo up
  done
  ip -n "$a" -4 addr show dev "$dev_a" | grep -q "inet $address_a/24" || fail "namespace $a has no address"
}
two_hosts_namespaces=()
remove_two_hosts() {
  local ns
  for ns in "${two_hosts_namespaces[@]}"; do ip netns del "$ns" 2>/dev/null || true; done
}
cleanup_hooks+=(remove_two_hosts)

# in_ns NS NAME COMMAND...: a process of the test in namespace NS, with this
# test's DDS domain, its output in $scratch/NAME.log, its PID added to started
# (and in $!).
in_ns() {
  local ns=$1 name=$2
  shift 2
  ip netns exec "$ns" env SERVO_DDS_DOMAIN="${SERVO_DDS_DOMAIN:-}" "$@" >"$scratch/$name.log" 2>&1 &
  started+=($!)
}

# json FILE EXPR: a value out of a JSON file (python3 is on every machine here).
json() { python3 -c "import json,sys; d=json.load(open(sys.argv[1])); print(eval(sys.argv[2]))" "$1" "$2"; }

# The checks of traces by Foxglove's own readers; check_trace and check_stream
# FILE... run the two every trace test uses.
checks="$SERVO_SOURCE/tests/mcap_node"
check_trace() { node "$checks/check_trace.mjs" "$@"; }
check_stream() { node "$checks/check_stream.mjs" "$@"; }
