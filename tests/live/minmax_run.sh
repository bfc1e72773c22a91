# servo-foxglove's min/max decimation beside servo-node in lockstep (the hour-long sine, stopped by
# SIGTERM): servo/rig/state decimated to 50 Hz, read by Foxglove's own client, every interval's
# two messages equal, field by field and bit for bit, to the extremes of the node's own trace's
# 1 kHz samples in that interval (check_minmax.mjs).
source "$(dirname "$0")/common.sh"
messages=${1:-200}
system=config/system/sim_node_lockstep.yaml
topic=servo/rig/state/minmax_50hz
start_foxglove "$system" "decimate:" "  - {topic: servo/rig/state, rate_hz: 50}"
grep -q "$topic" "$scratch/foxglove.log" || fail "the server did not say it decimates to $topic"
node "$here/check_minmax.mjs" watch "$url" "$topic" "$messages" "$scratch/received.json" \
  > "$scratch/client.log" 2>&1 &
client_pid=$!
started+=("$client_pid")
for _ in $(seq 1 100); do
  grep -q "subscribed to $topic" "$scratch/foxglove.log" && break
  kill -0 "$client_pid" 2>/dev/null || fail "the client exited before it subscribed"
  sleep 0.1
done
grep -q "subscribed to $topic" "$scratch/foxglove.log" || fail "the client did not subscribe"
"$SERVO_BIN/servo-node" --system "$system" --experiment tests/live/configs/sine_hour.yaml \
  --id dsftsc_feso --trace "$scratch/node.mcap" > "$scratch/node.log" 2>&1 &
node_pid=$!
started+=("$node_pid")
wait_exit "$client_pid" 150 || fail "the client still runs after 150 s"
wait "$client_pid" || fail "the client's checks failed"
cat "$scratch/client.log"
kill -TERM "$node_pid"
wait_exit "$node_pid" 60 || fail "servo-node still runs 60 s after SIGTERM"
wait "$node_pid" || fail "servo-node failed"
stop_foxglove
grep -q "error" "$scratch/foxglove.log" && fail "servo-foxglove logged an error"
node "$here/check_minmax.mjs" compare "$scratch/received.json" "$scratch/node.mcap" \
  servo/rig/state 50 || fail "the decimated channel differs from the trace's extremes"
echo PASS
