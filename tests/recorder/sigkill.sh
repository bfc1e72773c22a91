# kill -9 of servo-recorder in the middle of a servo-launch --trace run: the launcher carries on
# (--allow-recorder-loss) and finishes the run, and the file the recorder leaves (still named
# *_000.mcap: it was never finished) stream-reads with McapStreamReader up to its last complete
# chunk: every message decodes, each topic's sequences run 0, 1, 2, ... without a gap, and the
# values read agree with the run's CSV.
source "$(dirname "$0")/common.sh"
out="$scratch/run"
log="$scratch/launch.log"
# No `timeout` wrapper: $! must be the launcher itself (ctest's TIMEOUT bounds it).
"$SERVO_BIN/servo-launch" --system config/system/sim_lockstep.yaml \
  --experiment "$configs/sine_12s.yaml" --out "$out" --trace "$out/run.mcap" \
  --allow-recorder-loss >"$log" 2>&1 &
launch=$!
live="$out/run_dsftsc_feso_000.mcap"
# Bounded wait until the run is under way and the recorder has closed two chunks (a chunk is
# closed at 1 MiB or after 1 s), then kill it, found among the children of this launcher.
for _ in $(seq 1 600); do
  kill -0 "$launch" 2>/dev/null || { cat "$log"; fail "servo-launch ended early"; }
  if grep -q "servo-rig-sim: .* cycles" "$log" && [ -s "$live" ] &&
    check_stream "$live" --min-chunks 2 >/dev/null 2>&1; then
    break
  fi
  sleep 0.2
done
check_stream "$live" --min-chunks 2 >/dev/null 2>&1 || { kill "$launch"; cat "$log"; fail "no 2 chunks in time"; }
victim=$(pgrep -P "$launch" -f -- "servo-recorder " || true)
[ -n "$victim" ] || { kill "$launch"; cat "$log"; fail "no servo-recorder under launcher $launch"; }
kill -9 "$victim"
echo "killed servo-recorder, pid $victim"
wait_exit "$launch" 240 || { kill "$launch"; fail "servo-launch did not finish in 240 s"; }
wait "$launch" || { cat "$log"; fail "servo-launch failed after losing the recorder"; }
grep -q "servo-recorder (pid $victim) killed by signal 9" "$log" ||
  { cat "$log"; fail "the launcher did not report the lost recorder"; }
[ ! -e "$out/run_dsftsc_feso.mcap" ] || fail "a killed recording was renamed as if complete"
[ "$(wc -l <"$out/dsftsc_feso.csv")" -eq 12001 ] || fail "the run's CSV is incomplete"

check_stream "$live" --min-chunks 2 --min-messages 1 --expect-contiguous >"$scratch/stream.json" ||
  { cat "$scratch/stream.json"; fail "stream read of the killed recorder's file failed"; }
if check_trace "$live" >/dev/null 2>&1; then fail "the unfinished file passed the indexed check"; fi
python3 - "$scratch/stream.json" "$out/dsftsc_feso.csv" "$live" <<'PY'
import csv, json, os, sys
s = json.load(open(sys.argv[1]))
rows = list(csv.DictReader(open(sys.argv[2])))
assert s["truncated"] and not s["complete"], "the killed file is complete?"
topics = s["topics"]
per_cycle = ["servo/rig/state", "servo/observer/estimate", "servo/reference", "servo/rig/command",
             "servo/supervisor/status"] + [f"servo/controller/{c}/output"
                                           for c in ("dsftsc_feso", "dsftsc", "dsc", "pid")]
for t in per_cycle:
    assert t in topics, f"nothing read on {t}"
    v = topics[t]
    assert int(v["firstSequence"]) == 0 and v["count"] == int(v["lastSequence"]) + 1, (t, v)
    assert v["count"] < len(rows), (t, v["count"])  # killed mid-run
# The last message read on some topics, against the CSV row of its cycle.
checks = {"servo/rig/state": [("load_position", "load_position"), ("motor_speed", "motor_speed")],
          "servo/rig/command": [("current_command", "current_command")],
          "servo/observer/estimate": [("z5", "disturbance_estimate")],
          "servo/controller/dsftsc_feso/output": [("speed_command", "speed_command")]}
for t, pairs in checks.items():
    k = int(topics[t]["lastSequence"])
    for field, column in pairs:
        assert float(topics[t]["last"][field]) == float(rows[k][column]), (t, k, field)
counts = [topics[t]["count"] for t in per_cycle]
print(f"killed file: {s['bytes']} bytes, {s['chunks']} complete chunks, {s['messages']} messages "
      f"read ({min(counts)}..{max(counts)} a topic of {len(rows)} cycles), "
      f"{s['unreadTailBytes']} bytes of unfinished chunk lost")
PY
echo "PASS"
