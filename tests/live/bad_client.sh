# One bad client (bad_client.mjs KIND) against servo-foxglove while servo-node runs in lockstep
# and a good client is served: the bad one is refused or closed with a clear reason, the good one
# keeps receiving, the server logs why and keeps running.
source "$(dirname "$0")/common.sh"
kind=${1:?kind}
system=config/system/sim_node_lockstep.yaml
start_foxglove "$system" "max_clients: 8"
"$SERVO_BIN/servo-node" --system "$system" --experiment tests/live/configs/sine_120s.yaml \
  --id dsftsc_feso > "$scratch/node.log" 2>&1 &
node_pid=$!
started+=("$node_pid")
timeout 120 node "$here/bad_client.mjs" "$url" "$kind" --max-clients 8 > "$scratch/client.log" 2>&1 ||
  fail "bad client '$kind'"
cat "$scratch/client.log"
kill -0 "$foxglove_pid" 2>/dev/null || fail "servo-foxglove is gone"
case $kind in
  subprotocol | many) grep -q "servo-foxglove: refused" "$scratch/foxglove.log" ;;
  big) grep -q "servo-foxglove: closing client .*: a frame over max_message_kb" "$scratch/foxglove.log" ;;
  *) grep -q "servo-foxglove: closing client" "$scratch/foxglove.log" ;;
esac || fail "servo-foxglove did not log why"
stop_foxglove
echo PASS
