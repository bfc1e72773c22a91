# A manual run, as systemd would start it: every service and servo-recorder started by hand (no
# servo-launch), the rig waiting for the recorder too (--wait-for recorder), the recorder
# rotating every simulated second (--max-file-s 1). After the rig's last cycle, SIGTERM: FILE,
# FILE_001.mcap, ... each complete and indexed, each starting where the previous one ended, every
# cycle of the run in exactly one of them, and every process exits 0.
source "$(dirname "$0")/common.sh"
out="$scratch/run"
mkdir -p "$out"
sys=config/system/sim_lockstep.yaml
exp="$configs/sine_3s.yaml"
names=()  # parallel to started
start() {  # start NAME PROGRAM ARGS...: in the background, logged to $scratch/NAME.log
  local name="$1" program="$2"
  shift 2
  start_logged "$name" "$SERVO_BIN/$program" --system "$sys" --experiment "$exp" "$@"
  names+=("$name")
}
start recorder servo-recorder --out "$out/manual.mcap" --max-file-s 1
recorder=${started[0]}
start supervisor servo-supervisor --id dsftsc_feso
start observer servo-observer
for id in dsftsc_feso dsftsc dsc pid; do start "controller_$id" servo-controller --id "$id"; done
start rig servo-rig-sim --wait-for recorder
rig=${started[-1]}

wait_exit "$rig" 240 || fail "the rig did not finish within 240 s"
rig_status=0
wait "$rig" || rig_status=$?
((rig_status == 0)) || { cat "$scratch/rig.log"; fail "servo-rig-sim exited with $rig_status"; }
grep -q "finished at cycle 3000" "$scratch/rig.log" || { cat "$scratch/rig.log"; fail "rig run incomplete"; }
# The last samples reach the recorder within milliseconds of the rig's last cycle.
sleep 1
for i in "${!started[@]}"; do
  [ "${started[$i]}" = "$rig" ] && continue
  kill -TERM "${started[$i]}" 2>/dev/null || fail "${names[$i]} had already exited"
done
for i in "${!started[@]}"; do
  [ "${started[$i]}" = "$rig" ] && continue
  wait_exit "${started[$i]}" 30 || fail "${names[$i]} did not exit within 30 s of SIGTERM"
  status=0
  wait "${started[$i]}" || status=$?
  ((status == 0)) || { cat "$scratch/${names[$i]}.log"; fail "${names[$i]} exited with $status"; }
done
started=()  # every one waited for
grep -E "servo-recorder: (ready|stopping|.* samples received)" "$scratch/recorder.log" || true

files=("$out/manual.mcap" "$out"/manual_0*.mcap)
((${#files[@]} >= 3)) || fail "expected at least 3 files for 3 s at 1 s a file, got ${files[*]}"
[ ! -e "$out/manual_000.mcap" ] || fail "the first file was not renamed"
python3 - "$scratch/counts.json" <<'PY'
import json, sys
topics = ["servo/rig/state", "servo/observer/estimate", "servo/rig/command",
          "servo/supervisor/status"] + [f"servo/controller/{c}/output"
                                        for c in ("dsftsc_feso", "dsftsc", "dsc", "pid")]
counts = {t: 3000 for t in topics}
counts["servo/reference"] = 3001  # Reference(k + 1) goes out with cycle k's decision
json.dump(counts, open(sys.argv[1], "w"))
PY
check_trace "${files[@]}" --expect-counts "$(cat "$scratch/counts.json")" >"$scratch/summary.json" ||
  { grep -E "warn|error" "$scratch/recorder.log"; fail "check_trace rejected the rotated files"; }
python3 - "$scratch/summary.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
previous = {}
for f in d["files"]:
    assert f["metadata"]["servo.drops"]["dropped_in_file"] == "0", f["file"]
    times = []
    for topic, c in f["channels"].items():
        first, last = int(c["first"]["sequence"]), int(c["last"]["sequence"])
        assert first == previous.get(topic, -1) + 1, (f["file"], topic, first, previous.get(topic))
        assert c["count"] == last - first + 1, (f["file"], topic)
        previous[topic] = last
        times += [int(c["first"]["logTime"]), int(c["last"]["logTime"])]
    assert max(times) - min(times) <= 1_000_000_000, (f["file"], min(times), max(times))
    print(f"{f['file']}: {f['messages']} messages, t = {min(times) / 1e9:g}..{max(times) / 1e9:g} s")
seen = d["files"][-1]["metadata"]["servo.recorder"]
assert seen["missed_cycles"] == "0", seen
PY
echo "PASS"
