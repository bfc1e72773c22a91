#!/usr/bin/env bash
# Real time at 1 kHz with DDS Security off, SIGN and ENCRYPT, in one run: the
# 10 s sine experiment on sim_realtime (dsftsc_feso and pid) three times,
# once each, and one table of deadline misses, release-to-command latency
# and RMSE. Fresh credentials from deploy/security/make_credentials.sh.
#   bash bench/security/realtime_security.sh [BUILD_DIR]
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
bin=${1:-$root/build}/bin
out=$(mktemp -d /tmp/servo-rt-security.XXXXXX)
trap 'rm -rf "$out"' EXIT
export SERVO_DDS_DOMAIN=${SERVO_DDS_DOMAIN:-191}
cd "$root"
"$root/deploy/security/make_credentials.sh" "$out/cred" > /dev/null
base=$root/config/system
for mode in off sign encrypt; do
  system="$out/system_$mode.yaml"
  sed -E "s#: (\.\./[^ ]*)#: $base/\1#" config/system/sim_realtime.yaml > "$system"
  [ $mode = off ] || printf 'security:\n  directory: %s\n  protection: %s\n' "$out/cred" $mode >> "$system"
  "$bin/servo-launch" --system "$system" --experiment config/experiments/sine.yaml \
    --out "$out/$mode" --controllers dsftsc_feso,pid > "$out/$mode.log" 2>&1 || {
    tail -20 "$out/$mode.log"; exit 1; }
done
python3 - "$out" <<'PY'
import json, sys
out = sys.argv[1]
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
