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

# json FILE EXPR: a value out of a JSON file (python3 is on every machine here).
json() { python3 -c "import json,sys; d=json.load(open(sys.argv[1])); print(eval(sys.argv[2]))" "$1" "$2"; }

# The checks of traces by Foxglove's own readers; check_trace and check_stream
# FILE... run the two every trace test uses.
checks="$SERVO_SOURCE/tests/mcap_node"
check_trace() { node "$checks/check_trace.mjs" "$@"; }
check_stream() { node "$checks/check_stream.mjs" "$@"; }
