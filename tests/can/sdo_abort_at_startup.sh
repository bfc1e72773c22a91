# An SDO abort during the drive's configuration stops servo-can-bridge
# before it runs (no DDS participant, non-zero exit), naming the object and
# the abort code: the simulated drive aborts every access to 0x6060 (modes
# of operation) with 0x08000022.
source "$(dirname "$0")/common.sh"
can_system lockstep "simulated_drive: {inject: ['sdo-abort@0x6060:0x08000022']}"
set +e
timeout 60 "$SERVO_BIN/servo-can-bridge" --system "$scratch/system.yaml" \
  --experiment "$configs/sine_short.yaml" > "$scratch/out" 2>&1
status=$?
set -e
cat "$scratch/out"
[ "$status" -ne 0 ] && [ "$status" -ne 124 ] || fail "exit status $status"
grep -q "0x6060:00" "$scratch/out" || fail "the object 0x6060:00 is not named"
grep -q "0x08000022" "$scratch/out" || fail "the abort code is not named"
grep -q "present device state" "$scratch/out" || fail "the abort code's meaning is not given"
! grep -qi "ready\|cycles of" "$scratch/out" || fail "the bridge went on after the abort"
echo "PASS (exit $status)"
