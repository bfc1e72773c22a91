# servo-foxglove beside servo-node in lockstep (an hour-long sine, dsftsc_feso, stopped by
# SIGTERM), read by Foxglove's own client: every channel advertised with a schema that parses;
# servo/rig/state and servo/supervisor/status decoded for N consecutive cycles, each sample byte
# for byte and in log time the node's own MCAP trace's; unsubscribe stops their data while the
# clock goes on.
source "$(dirname "$0")/common.sh"
samples=${1:-1000}
system=config/system/sim_node_lockstep.yaml
# Every sample of a run faster than real time: a buffer for it (the default keeps a slow
# link's state fresh instead, superseding state samples when the link is full).
start_foxglove "$system" "send_buffer_kb: 1024"
node "$here/check_live.mjs" watch "$url" "$scratch/received.json" --samples "$samples" \
  > "$scratch/client.log" 2>&1 &
client_pid=$!
started+=("$client_pid")
# The client is connected and subscribed before the first cycle.
wait_subscribed "$client_pid" 2
node_for_client "$system" "$client_pid"
stop_foxglove
grep -q "error" "$scratch/foxglove.log" && fail "servo-foxglove logged an error"
node "$here/check_live.mjs" compare "$scratch/received.json" "$scratch/node.mcap" ||
  fail "the live samples differ from the trace"
echo PASS
