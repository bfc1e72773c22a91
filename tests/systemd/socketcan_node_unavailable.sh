# servo-node on the shipped config/system/can_node_socketcan.yaml, here: the
# system file and its drive file load, then the CAN drive rig cannot open
# socketcan:can0 (this kernel has no CAN; with CAN but no can0, no such
# interface) and the node stops before it runs: non-zero, in bounded time,
# saying why and naming can0, with no DDS participant made (it never said
# it runs cycles).
source "$(dirname "$0")/../support/common.sh"
: "${SERVO_DDS_DOMAIN:?}"

set +e
timeout 60 "$SERVO_BIN/servo-node" --system config/system/can_node_socketcan.yaml \
  --experiment config/experiments/sine.yaml --id dsftsc_feso >"$scratch/out" 2>&1
status=$?
set -e
cat "$scratch/out"
[ "$status" -ne 124 ] || fail "servo-node on can_node_socketcan.yaml did not stop within 60 s"
[ "$status" -ne 0 ] || fail "servo-node on can_node_socketcan.yaml exited 0"
grep -q "socketcan:can0" "$scratch/out" || fail "no message naming socketcan:can0"
if python3 -c "import socket; socket.socket(socket.AF_CAN, socket.SOCK_RAW, socket.CAN_RAW)" 2>/dev/null; then
  grep -q "no such interface" "$scratch/out" || fail "no 'no such interface' message"
else
  grep -q "no CAN support" "$scratch/out" || fail "no 'no CAN support' message"
fi
# Stopped before it ran: no cycles, and no key of the files refused on the way.
! grep -q "cycles of" "$scratch/out" || fail "servo-node started its cycles"
! grep -q "key '" "$scratch/out" || fail "a config key was refused: the files should load"
echo "PASS (exit $status)"
