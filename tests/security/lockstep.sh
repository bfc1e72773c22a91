# With DDS Security on (ENCRYPT), servo-launch on sim_lockstep with sine_short
# still gives the same load position as servo-experiment at every sample
# (|diff| <= 1e-12 rad) for every controller, and the same metrics. Every
# service runs with its own role's identity and permissions: a role missing
# a topic would stop the run.
source "$(dirname "$0")/common.sh"
credentials "$scratch/cred"
secure_system config/system/sim_lockstep.yaml "$scratch/system.yaml" "$scratch/cred" encrypt
"$SERVO_BIN/servo-experiment" --config tests/services/configs/sine_short.yaml --out "$scratch/inproc" --quiet
timeout 700 "$SERVO_BIN/servo-launch" --system "$scratch/system.yaml" \
  --experiment tests/services/configs/sine_short.yaml --out "$scratch/dds" > "$scratch/launch.log" 2>&1 ||
  { tail -n 30 "$scratch/launch.log"; fail "servo-launch failed"; }
grep -q "DDS Security with $scratch/cred/governance_encrypt.p7s" "$scratch/dds"/*.log "$scratch/launch.log" 2>/dev/null ||
  grep -rq "DDS Security with" "$scratch/dds" "$scratch/launch.log" || fail "no participant reported DDS Security"
python3 "$SERVO_SOURCE/tests/support/compare_runs.py" "$scratch/inproc" "$scratch/dds"
echo "PASS"
