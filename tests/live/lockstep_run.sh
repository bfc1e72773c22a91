# servo-foxglove beside servo-node in lockstep (an hour-long sine, dsftsc_feso, stopped by
# SIGTERM), read by Foxglove's own
# client: every channel advertised with a schema that parses; servo/rig/state and
# servo/supervisor/status decoded for N consecutive cycles, each sample byte for byte and in log
# time the node's own MCAP trace's; unsubscribe stops their data while the clock goes on.
source "$(dirname "$0")/common.sh"
samples=${1:-1000}
system=config/system/sim_node_lockstep.yaml
start_foxglove "$system"
node "$here/check_live.mjs" watch "$url" "$scratch/received.json" --samples "$samples" \
  > "$scratch/client.log" 2>&1 &
client_pid=$!
started+=("$client_pid")
# The client is connected and subscribed before the first cycle.
for _ in $(seq 1 100); do
  [ "$(grep -c "subscribed to" "$scratch/foxglove.log")" -ge 2 ] && break
  kill -0 "$client_pid" 2>/dev/null || fail "the client exited before it subscribed"
  sleep 0.1
done
[ "$(grep -c "subscribed to" "$scratch/foxglove.log")" -ge 2 ] || fail "the client did not subscribe"
"$SERVO_BIN/servo-node" --system "$system" --experiment tests/live/configs/sine_hour.yaml \
  --id dsftsc_feso --trace "$scratch/node.mcap" > "$scratch/node.log" 2>&1 &
node_pid=$!
started+=("$node_pid")
wait_exit "$client_pid" 150 || fail "the client still runs after 150 s"
wait "$client_pid" || fail "the client's checks failed"
cat "$scratch/client.log"
# The run is long (its readers may match late): stopped by SIGTERM, under control, its trace
# then complete up to the stop.
kill -TERM "$node_pid"
wait_exit "$node_pid" 60 || fail "servo-node still runs 60 s after SIGTERM"
wait "$node_pid" || fail "servo-node failed"
stop_foxglove
grep -q "error" "$scratch/foxglove.log" && fail "servo-foxglove logged an error"
node "$here/check_live.mjs" compare "$scratch/received.json" "$scratch/node.mcap" ||
  fail "the live samples differ from the trace"
echo PASS
