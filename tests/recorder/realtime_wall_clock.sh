# A real-time run (servo-node, 3 s sine) recorded twice, by servo-recorder over DDS and by the
# node's own --trace: Foxglove's reader (McapIndexedReader) finds each file's log times on the
# wall clock of the recording (the last within a second of the run's end, none outside it, every
# topic of a cycle at that cycle's release), and servo.run says time_base wall_clock with the
# recording's wall-clock start, end and measured duration. Both files also pass check_trace.
source "$(dirname "$0")/common.sh"
system=config/system/sim_node_realtime.yaml
experiment="$configs/sine_3s.yaml"
now() { date +%s%N; }

after=$(now)
"$SERVO_BIN/servo-recorder" --system "$system" --experiment "$experiment" \
  --out "$scratch/recorded.mcap" >"$scratch/recorder.log" 2>&1 &
recorder=$!
started+=("$recorder")
timeout 120 "$SERVO_BIN/servo-node" --system "$system" --experiment "$experiment" \
  --id dsftsc_feso --wait-for recorder --trace "$scratch/node.mcap" >"$scratch/node.log" 2>&1 ||
  { cat "$scratch/node.log" "$scratch/recorder.log"; fail "servo-node failed"; }
before=$(now)
grep -q "trace $scratch/node.mcap: [0-9]* samples written, 0 dropped" "$scratch/node.log" ||
  { cat "$scratch/node.log"; fail "the node did not report a complete trace"; }
# The last samples reach the recorder within milliseconds of the node's last cycle.
sleep 0.5
kill -TERM "$recorder"
wait_exit "$recorder" 20 || fail "the recorder did not stop within 20 s of SIGTERM"
status=0
wait "$recorder" || status=$?
started=()
((status == 0)) || { cat "$scratch/recorder.log"; fail "servo-recorder exited with $status"; }
stopped=$(now)

for trace in node recorded; do
  check_trace "$scratch/$trace.mcap" >"$scratch/$trace.summary.json" ||
    fail "check_trace rejected $trace.mcap"
  node "$checks/check_wall_clock.mjs" "$scratch/$trace.mcap" --after "$after" --before "$before" \
    --stopped "$stopped" >"$scratch/$trace.clock.json" ||
    { cat "$scratch/$trace.clock.json"; fail "$trace.mcap is not on the wall clock of its recording"; }
  python3 - "$scratch/$trace.clock.json" <<'PY'
import json, sys
c = json.load(open(sys.argv[1]))
print(f"{c['recorder']}: {c['messages']} messages, time_base {c['time_base']}, started "
      f"{c['wall_clock_start']}, recorded {c['recording_duration_s']} s; first log time "
      f"{c['first_log_time_after_test_start_ms']:.1f} ms after the test started, last "
      f"{c['last_log_time_before_test_end_ms']:.1f} ms before the run's end; RigState spans "
      f"{c['rig_state_span_ms']:.1f} ms for {c['rig_state_schedule_ms']:.0f} ms of cycles; "
      f"topics within {c['max_spread_from_rig_state_ms']:.3f} ms of their cycle's RigState")
PY
done
echo PASS
