# A scripted switch dsftsc_feso -> dsc -> dsftsc_feso during sine tracking:
# no trip, and a max error within 2x that of the unswitched run.
source "$(dirname "$0")/common.sh"
"$SERVO_BIN/servo-experiment" --config config/experiments/sine.yaml --out "$scratch/plain" \
  --controllers dsftsc_feso --quiet
timeout 250 "$SERVO_BIN/servo-launch" --system config/system/sim_lockstep.yaml \
  --experiment "$configs/sine_switch.yaml" --out "$scratch/switched"
plain=$(json "$scratch/plain/metrics.json" 'd["controllers"]["dsftsc_feso"]["mae_deg"]')
switched=$(json "$scratch/switched/metrics.json" 'd["controllers"]["dsftsc_feso"]["mae_deg"]')
status="$scratch/switched/dsftsc_feso_status.json"
echo "max error: unswitched $plain deg, switched $switched deg"
echo "switches: $(json "$status" 'd["switches"]')"
[ "$(json "$status" 'd["trips"]')" = 0 ] || fail "the supervisor tripped: $(json "$status" 'd["fault_reason"]')"
[ "$(json "$scratch/switched/metrics.json" 'd["controllers"]["dsftsc_feso"]["fault_time_s"]')" = -1 ] || fail "fault"
[ "$(json "$status" '[(s["cycle"], s["to"]) for s in d["switches"]]')" = "[(3600, 'dsc'), (5000, 'dsftsc_feso')]" ] ||
  fail "switches not at the scripted cycles"
# metrics.json says the figures under dsftsc_feso are three controllers' runs.
[ "$(json "$scratch/switched/metrics.json" '[(s["from_cycle"], s["controller"]) for s in d["controllers"]["dsftsc_feso"]["driven_by"]]')" = "[(0, 'dsftsc_feso'), (3600, 'dsc'), (5000, 'dsftsc_feso')]" ] ||
  fail "metrics.json does not say who drove the switched run"
python3 -c "import sys; sys.exit(0 if float('$switched') <= 2 * float('$plain') else 1)" ||
  fail "switched max error $switched > 2 x $plain"
echo "PASS"
