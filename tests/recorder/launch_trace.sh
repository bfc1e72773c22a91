# servo-launch --trace on a real lockstep run of every service (3 s, dsftsc_feso driving): the
# recorder's file is complete and indexed (CRCs, Statistics), every message decodes with its
# channel's IDL schema to exactly what the run's CSV holds for that cycle, every topic has one
# message a cycle, the run's metadata is there, nothing was dropped, and --plots drew the trace.
source "$(dirname "$0")/common.sh"
out="$scratch/run"
log="$scratch/launch.log"
timeout 280 "$SERVO_BIN/servo-launch" --system config/system/sim_lockstep.yaml \
  --experiment "$configs/sine_3s.yaml" --out "$out" --trace "$out/run.mcap" \
  --plots "$scratch/plots" >"$log" 2>&1 || { cat "$log"; fail "servo-launch failed"; }
trace="$out/run_dsftsc_feso.mcap"
[ -s "$trace" ] || { cat "$log"; fail "no trace $trace"; }
[ ! -e "$out/run_dsftsc_feso_000.mcap" ] || fail "the recording was not renamed"
grep "servo-recorder: .* samples received" "$log" || fail "the recorder did not report its counts"

# The run's CSV as check_trace expectations (topic,sequence,field,value), values copied verbatim
# (%.17g: exact doubles), and the message count of every topic.
python3 - "$out/dsftsc_feso.csv" "$scratch/expected.csv" "$scratch/counts.json" <<'PY'
import csv, json, sys
from decimal import Decimal
rows = list(csv.DictReader(open(sys.argv[1])))
cycles = len(rows)
assert cycles == 3000, cycles
outputs = [f"servo/controller/{c}/output" for c in ("dsftsc_feso", "dsftsc", "dsc", "pid")]
fields = {
    "servo/rig/state": [("load_position", "load_position"), ("motor_position", "motor_position"),
                        ("load_speed", "load_speed"), ("motor_speed", "motor_speed"),
                        ("true_lumped_disturbance", "lumped_disturbance"),
                        ("true_disturbance_torque", "disturbance_torque")],
    "servo/reference": [("position", "reference")],
    "servo/observer/estimate": [("z5", "disturbance_estimate")],
    "servo/rig/command": [("current_command", "current_command")],
    # The driving controller's output is what the CSV's controller columns hold.
    outputs[0]: [("speed_command", "speed_command"), ("current_command", "controller_current"),
                 ("position_error", "error"), ("compensation_current", "compensation_current"),
                 ("rho1", "rho1"), ("rho2", "rho2"), ("sigma0", "sigma0"),
                 ("epsilon", "epsilon"), ("varsigma", "varsigma")],
    "servo/supervisor/status": [],
}
for topic in outputs[1:]:
    fields[topic] = []
with open(sys.argv[2], "w") as f:
    f.write("topic,sequence,field,value\n")
    for k, row in enumerate(rows):
        log_time = int(Decimal(row["t"]) * 1000000000)  # t is %.6f: exact in ns
        for topic, pairs in fields.items():
            f.write(f"{topic},{k},cycle,{k}\n")
            f.write(f"{topic},{k},@log_time,{log_time}\n")
            f.write(f"{topic},{k},@publish_time,{log_time}\n")
            for field, column in pairs:
                f.write(f"{topic},{k},{field},{row[column]}\n")
        f.write(f"servo/supervisor/status,{k},active_controller,dsftsc_feso\n")
    # Reference(k + 1) goes out with the decision of cycle k: the last cycle's is one more.
    f.write(f"servo/reference,{cycles},cycle,{cycles}\n")
    f.write(f"servo/reference,{cycles},@log_time,{cycles * 1000000}\n")
counts = {topic: cycles for topic in fields}
counts["servo/reference"] = cycles + 1
json.dump(counts, open(sys.argv[3], "w"))
PY

# On failure, the first gaps on each topic say which cycles were lost.
gaps() {
  check_stream "$trace" --expect-contiguous | python3 -c '
import json, sys
d = json.load(sys.stdin)
for t, v in d["topics"].items():
    print(f"  {t}: {v[\"count\"]} messages, sequences {v[\"firstSequence\"]}..{v[\"lastSequence\"]}")
for p in d["problems"][:12]:
    print("  " + p)' || true
  grep "servo-recorder" "$log" || true
}
check_trace "$trace" --expect-counts "$(cat "$scratch/counts.json")" --csv "$scratch/expected.csv" \
  >"$scratch/summary.json" || { gaps; fail "check_trace rejected the recorder's file"; }
check_stream "$trace" --expect-contiguous >"$scratch/stream.json" ||
  { gaps; fail "stream read of the recorder's file failed"; }

python3 - "$scratch/summary.json" "$scratch/stream.json" "$trace" "$configs/sine_3s.yaml" <<'PY'
import json, os, re, sys
summary = json.load(open(sys.argv[1]))
stream = json.load(open(sys.argv[2]))
f = summary["files"][0]
meta = f["metadata"]
run, config, drops = meta["servo.run"], meta["servo.config"], meta["servo.drops"]
assert run["experiment"] == "sine_3s" and run["mode"] == "lockstep", run
assert run["controllers"] == "dsftsc_feso,dsftsc,dsc,pid", run["controllers"]
assert re.fullmatch(r"[0-9a-f]{40}", run["git_revision"]), run["git_revision"]
assert config["experiment"] == open(sys.argv[4]).read(), "experiment text differs"
assert config["system"] == open("config/system/sim_lockstep.yaml").read(), "system text differs"
assert meta["servo.rig"]["gear_ratio"] == "170", meta["servo.rig"]
assert drops["dropped_total"] == "0", drops
seen = meta["servo.recorder"]
assert seen["missed_cycles"] == "0" and seen["out_of_order"] == "0", seen
for topic in f["channels"]:
    assert seen[f"topic:{topic}:first_cycle"] == "0", (topic, seen)
assert int(drops["written_total"]) == int(f["messages"]), (drops["written_total"], f["messages"])
assert stream["complete"] and not stream["truncated"], stream
assert stream["messages"] == int(f["messages"]), (stream["messages"], f["messages"])
print(f"trace: {f['messages']} messages in {f['chunks']} {'/'.join(f['compression'])} chunks, "
      f"{os.path.getsize(sys.argv[3])} bytes, {drops['dropped_total']} dropped; "
      f"every value equal to the CSV's")
PY

for plot in position tracking_error motor_speed current disturbance supervisor; do
  [ -s "$scratch/plots/dsftsc_feso/run_dsftsc_feso_$plot.png" ] || fail "no $plot plot"
done
echo "PASS"
