# SIGTERM to servo-can-bridge while the motor turns (lockstep, the simulated
# drive on a private virtual bus, the services as processes): the bridge
# stops the motor under control before it exits. In its candump log (read
# with python3-can, check_release.py): quick stop (controlword 0x0B) with
# the motor turning, SYNC and the TPDOs each period while the drive ramps on
# 0x6085, zero torque from then on, the statusword switch on disabled, then
# shutdown (0x06), then NMT enter pre-operational to node 1; the bridge
# exits 0.
source "$(dirname "$0")/common.sh"
log="$scratch/bus.log"
can_system lockstep "candump_log: $log" "simulated_drive: {inject: []}"
sed -i 's/^controllers: .*/controllers: [dsftsc_feso, pid]/' "$scratch/system.yaml"
system="$scratch/system.yaml"
experiment="$SERVO_SOURCE/tests/node/configs/sine_30s.yaml"
start_logged observer "$SERVO_BIN/servo-observer" --system "$system" --experiment "$experiment"
for id in dsftsc_feso pid; do
  start_logged "controller_$id" "$SERVO_BIN/servo-controller" --system "$system" \
    --experiment "$experiment" --id "$id"
done
start_logged supervisor "$SERVO_BIN/servo-supervisor" --system "$system" --experiment "$experiment" \
  --id dsftsc_feso
start_logged bridge "$SERVO_BIN/servo-can-bridge" --system "$system" --experiment "$experiment"
bridge_pid=${started[-1]}

# Running, and the sine well under way (its motor speed is zero only at
# its turning points, a few cycles of thousands).
ctl() { timeout 60 "$SERVO_BIN/servoctl" --system "$system" --discovery-timeout 15 "$@"; }
running=0
for _ in $(seq 1 20); do
  if ctl status 2>/dev/null | grep -q "^  state  *RUNNING"; then
    running=1
    break
  fi
  sleep 1
done
[ "$running" = 1 ] || fail "the run never reported RUNNING"
sleep 3
kill -0 "$bridge_pid" || fail "the bridge ended before the signal"
kill -TERM "$bridge_pid"
wait_exit "$bridge_pid" 30 || fail "the bridge still runs 30 s after SIGTERM"
set +e
wait "$bridge_pid"
status=$?
set -e
grep "servo-can-bridge: " "$scratch/bridge.log" | tail -n 4
[ "$status" = 0 ] || fail "the bridge exited $status after SIGTERM"
grep -q "released in" "$scratch/bridge.log" || fail "the bridge did not say it released the drive"
/usr/bin/python3 "$SERVO_SOURCE/tests/can/check_release.py" "$log" --node 1 \
  --deceleration 2000 || fail "the release on the bus"
echo "PASS"
