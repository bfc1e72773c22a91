# On a kernel without CAN, servo-can-bridge --bus socketcan:can0 exits
# non-zero before anything runs, saying the kernel has no CAN support and
# how to run the simulated drive instead. (With CAN but no can0 it names
# the interface; either way it must not start.)
source "$(dirname "$0")/common.sh"
can_system lockstep
set +e
timeout 60 "$SERVO_BIN/servo-can-bridge" --system "$scratch/system.yaml" \
  --experiment "$configs/sine_short.yaml" --bus socketcan:can0 2> "$scratch/err" > "$scratch/out"
status=$?
set -e
cat "$scratch/err" "$scratch/out"
[ "$status" -ne 0 ] || fail "servo-can-bridge --bus socketcan:can0 exited 0"
[ "$status" -ne 124 ] || fail "servo-can-bridge --bus socketcan:can0 did not exit"
if python3 -c "import socket,sys; socket.socket(socket.AF_CAN, socket.SOCK_RAW, socket.CAN_RAW)" 2>/dev/null; then
  grep -q "no such interface" "$scratch/err" "$scratch/out" || fail "no message naming can0"
else
  grep -q "no CAN support" "$scratch/err" "$scratch/out" || fail "no 'no CAN support' message"
  grep -q "servo-can-drive-sim" "$scratch/err" "$scratch/out" || fail "no hint at the simulated drive"
fi
echo "PASS (exit $status)"
