# servo-node --trace in lockstep (3 s sine, dsftsc_feso driving, the three
# others shadowing): the node's own MCAP file is complete and indexed, every
# topic has one message a cycle, and every value equals servo-experiment's
# in-process run of the same experiment; nothing was dropped.
source "$(dirname "$0")/common.sh"
timeout 120 "$SERVO_BIN/servo-experiment" --config "$configs/sine_3s.yaml" --out "$scratch/inproc" \
  --controllers dsftsc_feso --quiet > "$scratch/experiment.log" 2>&1 || fail "servo-experiment"
timeout 120 "$SERVO_BIN/servo-node" --system config/system/sim_node_lockstep.yaml \
  --experiment "$configs/sine_3s.yaml" --id dsftsc_feso --trace "$scratch/node.mcap" \
  > "$scratch/node.log" 2>&1 || fail "servo-node failed"
grep -q "trace $scratch/node.mcap: [0-9]* samples written, 0 dropped" "$scratch/node.log" ||
  fail "the node did not report a complete trace"
[ "$(python3 "$checks/expected_from_csv.py" "$scratch/inproc/dsftsc_feso.csv" "$scratch/expected.csv" \
  "$scratch/counts.json" dsftsc_feso)" = 3000 ] || fail "the in-process run has not 3000 cycles"
check_trace "$scratch/node.mcap" --expect-counts "$(cat "$scratch/counts.json")" \
  --csv "$scratch/expected.csv" > "$scratch/summary.json" || fail "check_trace rejected the node's file"
check_stream "$scratch/node.mcap" --expect-contiguous > "$scratch/stream.json" ||
  fail "stream read of the node's file failed"
python3 - "$scratch/summary.json" "$scratch/stream.json" <<'PY'
import json, sys
summary, stream = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
f = summary["files"][0]
run, drops = f["metadata"]["servo.run"], f["metadata"]["servo.drops"]
assert run["recorder"] == "servo-node" and run["mode"] == "lockstep", run
assert run["controllers"] == "dsftsc_feso,dsftsc,dsc,pid", run["controllers"]
assert drops["dropped_total"] == "0", drops
assert stream["complete"] and stream["messages"] == int(f["messages"]), stream
print(f"node trace: {f['messages']} messages, every value equal to the in-process run's")
PY
echo PASS
