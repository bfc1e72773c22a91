#!/usr/bin/env bash
# The CAN drive bridge's figures, printed as tables:
#  1. bench_can: frames/s through the virtual bus (no bit timing / 1 Mbit/s)
#     and the time of one bridge cycle against the simulated drive;
#  2. real time at 1 kHz: the sine on sim_realtime (simulated rig) and on
#     can_sim_realtime (simulated CiA 402 drive over a 1 Mbit/s bit-timed
#     virtual bus): deadline misses, release-to-command latency, RMSE, and
#     the bridge's bus load.
#   bash bench/can/can_bench.sh [BUILD_DIR] [EXPERIMENT] [CONTROLLERS]
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
bin=${1:-$root/build}/bin
experiment=${2:-config/experiments/sine.yaml}
controllers=${3:-dsftsc_feso,pid}
out=$(mktemp -d /tmp/servo-can-bench.XXXXXX)
trap 'rm -rf "$out"' EXIT
export SERVO_DDS_DOMAIN=${SERVO_DDS_DOMAIN:-191}
cd "$root"

"$bin/bench_can" --benchmark_format=json --benchmark_min_time=2 > "$out/bench.json" 2> "$out/bench.err"
python3 - "$out/bench.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
print("| benchmark | bit timing | time per item (us) | items/s | notes |")
print("|---|---|---|---|---|")
for b in d["benchmarks"]:
    name, arg = b["name"].split("/")[0], b["name"].split("/")[1]
    timing = "none" if arg == "0" else f"{int(arg) // 1000} kbit/s"
    if name == "BM_VirtualBusFrames":
        print(f"| virtual bus, 8-byte frames | {timing} | {b['real_time']:.2f} | {b['items_per_second']:.0f} frames/s | lost {b['lost']:.0f} |")
    else:
        print(f"| one bridge cycle (SYNC, 3 TPDOs, RPDO) | {timing} | {b['real_time']:.1f} | {1e6 / b['real_time']:.0f} cycles/s | bus load {b['bus_load_pct']:.1f} %, missing TPDOs {b['missing_tpdos']:.0f} |")
PY

"$bin/servo-launch" --system config/system/sim_realtime.yaml --experiment "$experiment" \
  --out "$out/sim" --controllers "$controllers" > "$out/sim.log" 2>&1 || { tail -20 "$out/sim.log"; exit 1; }
"$bin/servo-launch" --system config/system/can_sim_realtime.yaml --experiment "$experiment" \
  --out "$out/can" --controllers "$controllers" > "$out/can.log" 2>&1 || { tail -20 "$out/can.log"; exit 1; }
load=$(grep -o "bus load [0-9.]* %" "$out/can.log" | head -1 || true)
python3 - "$out" "$load" <<'PY'
import json, sys
out, load = sys.argv[1], sys.argv[2]
print()
print("| rig | controller | deadline misses | latency min / median / p99 / max (us) | RMSE (deg) | bus load |")
print("|---|---|---|---|---|---|")
for rig, d in (("simulated rig (sim_realtime)", "sim"), ("CAN drive sim (can_sim_realtime)", "can")):
    m = json.load(open(f"{out}/{d}/metrics.json"))["controllers"]
    t = json.load(open(f"{out}/{d}/timing.json"))["runs"]
    for cid, r in t.items():
        print(f"| {rig} | {cid} | {r['deadline_misses']} of {r['cycles']} | {r['latency_min_us']:.0f} / "
              f"{r['latency_median_us']:.0f} / {r['latency_p99_us']:.0f} / {r['latency_max_us']:.0f} | "
              f"{m[cid]['rmse_deg']:.5f} | {load.replace('bus load ', '') if d == 'can' else '-'} |")
PY
