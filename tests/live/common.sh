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
  wait_listening "$foxglove_pid" "$scratch/foxglove.log"
}

# wait_listening PID LOG: until servo-foxglove (PID) says in LOG that it listens (ws:// or
# wss://), 10 s at most; fails if it ends first.
wait_listening() {
  local pid=$1 log=$2
  for _ in $(seq 1 100); do
    grep -q "servo-foxglove: wss\?://" "$log" && return 0
    kill -0 "$pid" 2>/dev/null || fail "servo-foxglove exited at start ($(basename "$log"))"
    sleep 0.1
  done
  fail "servo-foxglove did not listen within 10 s ($(basename "$log"))"
}

# stop_foxglove: SIGTERM, a bounded wait, exit status 0.
stop_foxglove() { stop_cleanly "$foxglove_pid" servo-foxglove 10; }

# wait_subscribed CLIENT_PID COUNT [TOPIC [LOG]]: until the server's log (LOG, by default
# $scratch/foxglove.log) has COUNT subscriptions (to TOPIC, when not empty), 10 s at most; fails
# if the client ends first.
wait_subscribed() {
  local client_pid=$1 count=$2 pattern="subscribed to ${3:-}" log=${4:-$scratch/foxglove.log}
  for _ in $(seq 1 100); do
    [ "$(grep -c "$pattern" "$log")" -ge "$count" ] && return 0
    kill -0 "$client_pid" 2>/dev/null || fail "the client exited before it subscribed"
    sleep 0.1
  done
  fail "the client did not subscribe ($count x '$pattern')"
}

# node_for_client SYSTEM CLIENT_PID: servo-node in lockstep on an hour-long sine (dsftsc_feso),
# its trace in $scratch/node.mcap, until the client (started with its output in
# $scratch/client.log) ends, which must pass; then SIGTERM, and the node must end under control,
# its trace complete up to the stop. The run is long because the node's readers may match late.
node_for_client() {
  local system=$1 client_pid=$2 node_pid
  "$SERVO_BIN/servo-node" --system "$system" --experiment tests/live/configs/sine_hour.yaml \
    --id dsftsc_feso --trace "$scratch/node.mcap" > "$scratch/node.log" 2>&1 &
  node_pid=$!
  started+=("$node_pid")
  wait_exit "$client_pid" 150 || fail "the client still runs after 150 s"
  wait "$client_pid" || fail "the client's checks failed"
  cat "$scratch/client.log"
  stop_cleanly "$node_pid" servo-node 60
}
