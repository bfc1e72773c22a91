# A NaN in the active controller's output is rejected and counted, never
# applied; after the watchdog's N periods the fallback (pid) drives.
source "$(dirname "$0")/common.sh"
timeout 250 "$SERVO_BIN/servo-launch" --system "$configs/lockstep_nan.yaml" \
  --experiment "$configs/sine_short.yaml" --out "$scratch/run"
status="$scratch/run/dsftsc_feso_status.json"
cat "$status"
[ "$(json "$status" 'd["rejected_samples"] >= 5')" = True ] || fail "NaN samples not counted"
[ "$(json "$status" 'd["switches"][0]["to"]')" = pid ] || fail "no fallback to pid"
[ "$(json "$status" 'd["switches"][0]["cycle"] <= 3000 + 5 + 1')" = True ] || fail "fallback too late"
python3 - "$scratch/run/dsftsc_feso.csv" <<'PY' || fail "a NaN reached the drive"
import csv, math, sys
rows = list(csv.DictReader(open(sys.argv[1])))
assert all(math.isfinite(float(r["current_command"])) for r in rows)
print("every drive current finite; max |error| after 3 s:",
      max(abs(float(r["error"])) for r in rows if float(r["t"]) >= 3.0), "rad")
PY
echo "PASS"
