# servo-node refuses a system file that starts a process a service, naming
# the file and the key, before any DDS participant exists (exit 2).
source "$(dirname "$0")/common.sh"
set +e
"$SERVO_BIN/servo-node" --system config/system/sim_lockstep.yaml \
  --experiment config/experiments/sine.yaml --id pid > "$scratch/out.log" 2>&1
code=$?
set -e
[ "$code" = 2 ] || fail "exit $code, not 2"
grep -q "sim_lockstep.yaml: key 'composition'" "$scratch/out.log" || fail "no file and key named"
grep -q "DDS participant" "$scratch/out.log" && fail "a participant was created"
echo PASS
