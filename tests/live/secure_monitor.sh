# servo-foxglove under DDS Security (ENCRYPT) beside servo-node in lockstep: its participant takes
# the monitor identity, which may read every topic and write none. Foxglove's client decodes 200
# consecutive cycles of rig state and supervisor status through it, equal to the node's trace;
# the monitor identity of the same system, built as the server builds its participant
# (service::participant_options(system, "monitor", ...)), is refused an OperatorCommand writer.
source "$SERVO_SOURCE/tests/security/common.sh"
here="$SERVO_SOURCE/tests/live"
port=$((28000 + SERVO_DDS_DOMAIN))
: "${SECURITY_PROBE:?}"
credentials "$scratch/cred"
secure_system config/system/sim_node_lockstep.yaml "$scratch/system.yaml" "$scratch/cred" encrypt
printf "port: %s\nsend_buffer_kb: 1024\n" "$port" > "$scratch/foxglove.yaml"
"$SERVO_BIN/servo-foxglove" --system "$scratch/system.yaml" --config "$scratch/foxglove.yaml" \
  > "$scratch/foxglove.log" 2>&1 &
foxglove_pid=$!
started+=("$foxglove_pid")
for _ in $(seq 1 300); do
  grep -q "servo-foxglove: ws://" "$scratch/foxglove.log" && break
  kill -0 "$foxglove_pid" 2>/dev/null || { show_logs; fail "servo-foxglove exited at start"; }
  sleep 0.1
done
grep -q "DDS Security with" "$scratch/foxglove.log" || { show_logs; fail "servo-foxglove without DDS Security"; }
node "$here/check_live.mjs" watch "ws://127.0.0.1:$port" "$scratch/received.json" --samples 200 \
  > "$scratch/client.log" 2>&1 &
client_pid=$!
started+=("$client_pid")
for _ in $(seq 1 100); do
  [ "$(grep -c "subscribed to" "$scratch/foxglove.log")" -ge 2 ] && break
  sleep 0.1
done
# The authentication handshakes take seconds; unpaced, the node would run its 120 000 cycles
# before any reader matched. A collector with the launch identity (as two_hosts.sh uses it),
# started beside the server, holds cycle 0 until it is ready (--wait-for), and its reliable reader
# paces the run (200 to 3000 cycles a second here). The node is stopped once the client is
# done: SIGTERM ends it under control, its trace complete up to there.
"$SECURITY_PROBE" collect "$scratch/system.yaml" launch 120000 "$scratch/collected.csv" 600 \
  > "$scratch/collector.log" 2>&1 &
started+=("$!")
"$SERVO_BIN/servo-node" --system "$scratch/system.yaml" --experiment tests/live/configs/sine_120s.yaml \
  --id dsftsc_feso --wait-for collector --trace "$scratch/node.mcap" > "$scratch/node.log" 2>&1 &
node_pid=$!
started+=("$node_pid")
timeout 120 "$SECURITY_PROBE" monitor "$scratch/system.yaml" 60 > "$scratch/monitor.out" \
  2> "$scratch/monitor.log" || { show_logs; fail "monitor probe failed"; }
cat "$scratch/monitor.out"
grep -q "^monitor_operator_writer=refused" "$scratch/monitor.out" ||
  fail "the monitor identity was allowed an OperatorCommand writer"
for _ in $(seq 1 1800); do kill -0 "$client_pid" 2>/dev/null || break; sleep 0.1; done
wait "$client_pid" || { show_logs; fail "the client's checks failed"; }
cat "$scratch/client.log"
kill -0 "$node_pid" 2>/dev/null || { show_logs; fail "the run ended before the client was done"; }
kill -TERM "$node_pid"
for _ in $(seq 1 300); do kill -0 "$node_pid" 2>/dev/null || break; sleep 0.1; done
wait "$node_pid" || { show_logs; fail "servo-node did not stop cleanly on SIGTERM"; }
node "$here/check_live.mjs" compare "$scratch/received.json" "$scratch/node.mcap" ||
  fail "the live samples differ from the trace"
echo PASS
