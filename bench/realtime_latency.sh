#!/usr/bin/env bash
# Real-time mode at 1 kHz: runs the 10 s sine experiment on sim_realtime
# (and on sim_lockstep for the reference score) and prints deadline misses,
# release-to-command latency and RMSE as a table.
#   bash bench/realtime_latency.sh [BUILD_DIR]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bin=${1:-$root/build}/bin
out=$(mktemp -d /tmp/servo-rt.XXXXXX)
trap 'rm -rf "$out"' EXIT
export SERVO_DDS_DOMAIN=${SERVO_DDS_DOMAIN:-190}
cd "$root"
"$bin/servo-launch" --system config/system/sim_lockstep.yaml --experiment config/experiments/sine.yaml \
  --out "$out/lockstep" --controllers dsftsc_feso,pid > "$out/lockstep.log" 2>&1
"$bin/servo-launch" --system config/system/sim_realtime.yaml --experiment config/experiments/sine.yaml \
  --out "$out/realtime" --controllers dsftsc_feso,pid > "$out/realtime.log" 2>&1 || {
  tail -20 "$out/realtime.log"; exit 1; }
python3 - "$out" <<'PY'
import json, sys
out = sys.argv[1]
lock = json.load(open(f"{out}/lockstep/metrics.json"))["controllers"]
rt = json.load(open(f"{out}/realtime/metrics.json"))["controllers"]
timing = json.load(open(f"{out}/realtime/timing.json"))["runs"]
print("| controller | deadline misses | latency min / median / p99 / max (us) | RMSE real-time (deg) | RMSE lockstep (deg) | ratio |")
print("|---|---|---|---|---|---|")
for cid, t in timing.items():
    r, l = rt[cid]["rmse_deg"], lock[cid]["rmse_deg"]
    print(f"| {cid} | {t['deadline_misses']} of {t['cycles']} | {t['latency_min_us']:.0f} / {t['latency_median_us']:.0f} / "
          f"{t['latency_p99_us']:.0f} / {t['latency_max_us']:.0f} | {r:.5f} | {l:.5f} | {r / l:.3f} |")
PY
