# Shared by the live tests: where things are, a scratch dir, servo-foxglove on its own port, and
# the processes this test started (only those, by PID), ended on exit.
source "$(dirname "${BASH_SOURCE[0]}")/../support/common.sh"
: "${SERVO_DDS_DOMAIN:?}"
here="$SERVO_SOURCE/tests/live"
# One port a domain: two live tests never share one.
port=$((28000 + SERVO_DDS_DOMAIN))
url="ws://127.0.0.1:$port"

# start_foxglove SYSTEM [EXTRA YAML LINES]: servo-foxglove on $port, listening when it returns.
start_foxglove() {
  local system="$1"
  shift
  { echo "port: $port"; for line in "$@"; do echo "$line"; done; } > "$scratch/foxglove.yaml"
  "$SERVO_BIN/servo-foxglove" --system "$system" --config "$scratch/foxglove.yaml" \
    > "$scratch/foxglove.log" 2>&1 &
  foxglove_pid=$!
  started+=("$foxglove_pid")
  for _ in $(seq 1 100); do
    grep -q "servo-foxglove: ws://" "$scratch/foxglove.log" && return 0
    kill -0 "$foxglove_pid" 2>/dev/null || fail "servo-foxglove exited at start"
    sleep 0.1
  done
  fail "servo-foxglove did not listen within 10 s"
}

# stop_foxglove: SIGTERM, a bounded wait, exit status 0.
stop_foxglove() {
  kill -TERM "$foxglove_pid"
  wait_exit "$foxglove_pid" 10 || fail "servo-foxglove still runs 10 s after SIGTERM"
  wait "$foxglove_pid" || fail "servo-foxglove exited with $?"
}
