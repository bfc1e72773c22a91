# A deliberately bad controller (500 A from 2 s) is clamped to the current
# limit and then trips FAULT, with the reason in SupervisorStatus, and no
# current above the limit ever reaches the drive.
source "$(dirname "$0")/common.sh"
timeout 250 "$SERVO_BIN/servo-launch" --system "$configs/lockstep_huge_current.yaml" \
  --experiment "$configs/sine_short.yaml" --out "$scratch/run"
status="$scratch/run/dsftsc_feso_status.json"
cat "$status"
[ "$(json "$status" 'd["state_name"]')" = FAULT ] || fail "the supervisor did not trip"
json "$status" 'd["fault_reason"]' | grep -q "overspeed" || fail "no overspeed in the fault reason"
[ "$(json "$status" 'd["current_limit_hits"] > 0')" = True ] || fail "the command was not clamped"
python3 - "$scratch/run/dsftsc_feso.csv" <<'PY' || fail "a current above 20 A reached the drive"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
worst = max(abs(float(r["current_command"])) for r in rows)
tripped = next(float(r["t"]) for r in rows if r["fault"] == "1")
after = max(abs(float(r["current_command"])) for r in rows if r["fault"] == "1")
print(f"max drive current {worst} A, tripped at {tripped} s, current after the trip {after} A")
sys.exit(0 if worst <= 20.0 and after == 0.0 and 2.0 <= tripped < 3.0 else 1)
PY
echo "PASS"
