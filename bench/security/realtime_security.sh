#!/usr/bin/env bash
# Real time at 1 kHz with DDS Security off, SIGN and ENCRYPT, in one run: the
# 10 s sine experiment (dsftsc_feso and pid) three times, once each, and one
# table of deadline misses, release-to-command latency and RMSE. Fresh
# credentials from deploy/security/make_credentials.sh. SYSTEM is
# sim_node_realtime (servo-node, the deployed composition: security costs
# the topics, not the cycle) unless told, e.g. sim_realtime (a process a
# service: every hop of the cycle is authenticated and encrypted).
#   bash bench/security/realtime_security.sh [BUILD_DIR] [SYSTEM]
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
bin=${1:-$root/build}/bin
system_name=${2:-sim_node_realtime}
out=$(mktemp -d /tmp/servo-rt-security.XXXXXX)
trap 'rm -rf "$out"' EXIT
export SERVO_DDS_DOMAIN=${SERVO_DDS_DOMAIN:-191}
cd "$root"
"$root/deploy/security/make_credentials.sh" "$out/cred" > /dev/null
base=$root/config/system
for mode in off sign encrypt; do
  system="$out/system_$mode.yaml"
  sed -E "s#: (\.\./[^ ]*)#: $base/\1#" "config/system/$system_name.yaml" > "$system"
  [ $mode = off ] || printf 'security:\n  directory: %s\n  protection: %s\n' "$out/cred" $mode >> "$system"
  # Bounded: a run that hangs is reported, not waited for.
  timeout 300 "$bin/servo-launch" --system "$system" --experiment config/experiments/sine.yaml \
    --out "$out/$mode" --controllers dsftsc_feso,pid > "$out/$mode.log" 2>&1 || {
    echo "$mode: servo-launch failed or did not end within 300 s"; tail -20 "$out/$mode.log"; exit 1; }
done
python3 - "$out" "$system_name" <<'PY'
import json, sys
out, system = sys.argv[1], sys.argv[2]
print(f"system: {system}")
print("| security | controller | deadline misses | latency min / median / p99 / max (us) | RMSE (deg) |")
print("|---|---|---|---|---|")
for mode in ("off", "sign", "encrypt"):
    metrics = json.load(open(f"{out}/{mode}/metrics.json"))["controllers"]
    timing = json.load(open(f"{out}/{mode}/timing.json"))["runs"]
    for cid, t in timing.items():
        print(f"| {mode.upper() if mode != 'off' else 'off'} | {cid} | {t['deadline_misses']} of {t['cycles']} | "
              f"{t['latency_min_us']:.0f} / {t['latency_median_us']:.0f} / {t['latency_p99_us']:.0f} / "
              f"{t['latency_max_us']:.0f} | {metrics[cid]['rmse_deg']:.5f} |")
PY
