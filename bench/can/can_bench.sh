#!/usr/bin/env bash
# The CAN drive bridge's figures, printed as tables:
#  1. bench_can: frames/s through the virtual bus (no bit timing / 1 Mbit/s)
#     and the time of one bridge cycle against the simulated drive;
#  2. real time at 1 kHz: the sine with the simulated rig and with the
#     simulated CiA 402 drive over a 1 Mbit/s bit-timed virtual bus, each in
#     both compositions (sim_realtime, can_sim_realtime: a process a service;
#     sim_node_realtime, can_node_sim_realtime: servo-node): deadline misses,
#     release-to-command latency, RMSE, the bridge's bus load, steal time.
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

# Each real-time system in turn, with the hypervisor's steal time during its
# launch (/proc/stat, all CPUs): this VM's misses follow it.
steal_ms() { awk -v hz="$(getconf CLK_TCK)" '/^cpu /{print $9 * 1000 / hz}' /proc/stat; }
systems=(sim_realtime can_sim_realtime sim_node_realtime can_node_sim_realtime)
for system in "${systems[@]}"; do
  before=$(steal_ms)
  "$bin/servo-launch" --system "config/system/$system.yaml" --experiment "$experiment" \
    --out "$out/$system" --controllers "$controllers" > "$out/$system.log" 2>&1 ||
    { tail -20 "$out/$system.log"; exit 1; }
  python3 -c "print($(steal_ms) - $before)" > "$out/$system.steal"
done
python3 - "$out" "${systems[@]}" <<'PY'
import json, re, sys
out, systems = sys.argv[1], sys.argv[2:]
names = {"sim_realtime": "simulated rig, processes", "can_sim_realtime": "CAN drive sim, processes",
         "sim_node_realtime": "simulated rig, servo-node", "can_node_sim_realtime": "CAN drive sim, servo-node"}
print()
print("| rig and composition (system) | controller | deadline misses | latency min / median / p99 / max (us) "
      "| RMSE (deg) | bus load | steal during the launch (ms) |")
print("|---|---|---|---|---|---|---|")
for system in systems:
    m = json.load(open(f"{out}/{system}/metrics.json"))["controllers"]
    t = json.load(open(f"{out}/{system}/timing.json"))["runs"]
    load = re.search(r"bus load ([0-9.]+ %)", open(f"{out}/{system}.log").read())
    steal = float(open(f"{out}/{system}.steal").read())
    for cid, r in t.items():
        print(f"| {names[system]} ({system}) | {cid} | {r['deadline_misses']} of {r['cycles']} | "
              f"{r['latency_min_us']:.0f} / {r['latency_median_us']:.0f} / {r['latency_p99_us']:.0f} / "
              f"{r['latency_max_us']:.0f} | {m[cid]['rmse_deg']:.5f} | {load.group(1) if load else '-'} | "
              f"{steal:.0f} |")
PY
