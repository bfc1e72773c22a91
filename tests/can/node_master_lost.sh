# servo-node hosting the CAN drive bridge in real time (can_node_sim_realtime,
# a 30 s sine), its simulated drive a process of its own. The node's loss is
# the loss of the drive's master, and the drive stops by itself:
#  1. SIGSTOP the node for 2 s: the drive gets no RPDO for its deadline,
#     sends EMCY 0x8250 and quick-stops, then latches FAULT. On SIGCONT the
#     node does not command again by itself: its supervisor is in FAULT
#     naming 0x8250. servoctl reset, arm, start: the fault reset goes out on
#     the rising enable and the run goes on.
#  2. SIGKILL the node: the drive, alone, does the same, and ends itself and
#     the node's private bus.
# Each reaction: torque off within the ramp's time at the drive file's
# deceleration plus the drive's half second, motor speed never above 110 %
# of the limit, current within the drive's maximum.
source "$(dirname "$0")/common.sh"
source "$SERVO_SOURCE/tests/support/wait_exit.sh"
fail() {
  echo "FAIL: $*" >&2
  grep -E "servo-node: |servo-can-drive-sim: |servo-can-bridge: " "$scratch/node.log" | tail -n 40 >&2
  exit 1
}
experiment="$SERVO_SOURCE/tests/node/configs/sine_30s.yaml"
can_system_from can_node_sim_realtime node "simulated_drive: {inject: []}"
system="$scratch/node.yaml"
ctl() { timeout 60 "$SERVO_BIN/servoctl" --system "$system" --discovery-timeout 15 "$@"; }
field() { sed -n "s/^  $2  *//p" "$1"; }
state_is() { ctl status > "$scratch/status" 2>/dev/null && [ "$(field "$scratch/status" state)" = "$1" ]; }

"$SERVO_BIN/servo-node" --system "$system" --experiment "$experiment" --id dsftsc_feso \
  > "$scratch/node.log" 2>&1 &
node_pid=$!
started+=($node_pid)
for _ in $(seq 1 40); do state_is RUNNING && break; sleep 1; done
state_is RUNNING || fail "the node never reported RUNNING"
drive_pid=$(sed -n 's/.*simulated drive pid \([0-9]*\) on vbus:\([^ ]*\).*/\1/p' "$scratch/node.log")
bus=$(sed -n 's/.*simulated drive pid [0-9]* on vbus:\([^ ]*\).*/\1/p' "$scratch/node.log")
[ -n "$drive_pid" ] && [ -n "$bus" ] || fail "no simulated drive in the node's log"
started+=($drive_pid)
sleep 2

# 1. Frozen for 2 s.
kill -STOP "$node_pid"
sleep 2
kill -CONT "$node_pid"
sleep 1
for _ in $(seq 1 10); do state_is FAULT && break; sleep 1; done
state_is FAULT || fail "the node resumed after the freeze without a fault: $(cat "$scratch/status")"
reason=$(field "$scratch/status" 'fault reason')
echo "after the freeze: FAULT, $reason"
case "$reason" in *0x8250*) ;; *) fail "the fault does not name the drive's EMCY 0x8250: $reason" ;; esac
sleep 1
sleep 1
state_is FAULT || fail "the FAULT did not stay latched"
ctl reset > "$scratch/reset" 2>&1 || fail "reset: $(cat "$scratch/reset")"
cat "$scratch/reset"
ctl arm > "$scratch/arm" 2>&1 || fail "arm: $(cat "$scratch/arm")"
ctl start > "$scratch/start" 2>&1 || fail "start: $(cat "$scratch/start")"
for _ in $(seq 1 10); do state_is RUNNING && break; sleep 1; done
state_is RUNNING || fail "not RUNNING after reset, arm, start: $(cat "$scratch/status")"
sleep 2
state_is RUNNING || fail "the run did not go on after the reset: $(cat "$scratch/status")"
echo "reset, arm, start: RUNNING again"

# 2. Killed.
kill -KILL "$node_pid"
wait_exit "$drive_pid" 20 || fail "the orphaned drive did not end by itself"
[ ! -e "/dev/shm/servo-vbus-$bus" ] || fail "the private bus /dev/shm/servo-vbus-$bus was left behind"

python3 - "$scratch/node.log" "$SERVO_SOURCE/config/drives/sim_drive.yaml" <<'PY'
import re, sys, yaml
log, drive = open(sys.argv[1]).read(), yaml.safe_load(open(sys.argv[2]))
period, limit = 0.001, 3000 * 2 * 3.141592653589793 / 60  # the system's period, the experiment's limit
max_current = drive["max_torque_per_mille"] / 1000 * drive["rated_current_a"]
lost = [float(s) for s in re.findall(r"master lost at SYNC \d+: no RPDO for (\d+) ms", log)]
speeds = [float(s) for s in re.findall(r"quick-stop ramp from (-?[\d.]+) rad/s", log)]
ends = re.findall(r"master-loss reaction ended after (\d+) periods \(([^)]*)\): torque off, state (\w+); "
                  r"since the loss max \|motor speed\| ([\d.]+) rad/s, max \|current\| ([\d.]+) A", log)
assert len(lost) == 2 and len(ends) == 2, (lost, ends, log[-3000:])
for deadline_ms, v0, (periods, how, state, vmax, imax) in zip(lost, speeds, ends):
    bound = round((abs(v0) / drive["quick_stop_deceleration_rad_s2"] + 0.5) / period) + 1
    print(f"deadline {deadline_ms:.0f} ms, from {v0} rad/s: torque off after {periods} periods ({how}), "
          f"bound {bound}; state {state}; max |speed| {vmax} rad/s, max |current| {imax} A")
    assert deadline_ms == drive["rpdo_deadline_ms"], deadline_ms
    assert int(periods) <= bound, (periods, bound)
    assert state == "fault", state
    assert float(vmax) <= 1.1 * limit, vmax
    assert float(imax) <= max_current + 1e-6, imax
# The whole life of the orphan: no overspeed while it coasted on alone.
m = re.findall(r"since the master was lost: max \|motor speed\| ([\d.]+) rad/s", log)
assert m and float(m[-1]) <= 1.1 * limit, m
PY
echo PASS
