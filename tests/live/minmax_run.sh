# servo-foxglove's min/max decimation beside servo-node in lockstep (the hour-long sine, stopped by
# SIGTERM): servo/rig/state decimated to 50 Hz, read by Foxglove's own client, every interval's
# two messages equal, field by field and bit for bit, to the extremes of the node's own trace's
# 1 kHz samples in that interval (check_minmax.mjs).
source "$(dirname "$0")/common.sh"
messages=${1:-200}
system=config/system/sim_node_lockstep.yaml
topic=servo/rig/state/minmax_50hz
# Every interval of a run faster than real time: a buffer for it.
start_foxglove "$system" "send_buffer_kb: 1024" "decimate:" "  - {topic: servo/rig/state, rate_hz: 50}"
grep -q "$topic" "$scratch/foxglove.log" || fail "the server did not say it decimates to $topic"
node "$here/check_minmax.mjs" watch "$url" "$topic" "$messages" "$scratch/received.json" \
  > "$scratch/client.log" 2>&1 &
client_pid=$!
started+=("$client_pid")
wait_subscribed "$client_pid" 1 "$topic"
node_for_client "$system" "$client_pid"
stop_foxglove
grep -q "error" "$scratch/foxglove.log" && fail "servo-foxglove logged an error"
node "$here/check_minmax.mjs" compare "$scratch/received.json" "$scratch/node.mcap" \
  servo/rig/state 50 || fail "the decimated channel differs from the trace's extremes"
echo PASS
