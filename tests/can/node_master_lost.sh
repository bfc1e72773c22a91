# servo-node hosting the CAN drive bridge in real time (can_node_sim_realtime,
# a 30 s sine), its simulated drive a process of its own. The node's loss is
# the loss of the drive's master, and the drive stops by itself:
#  1. SIGSTOP the node for 2 s: the drive gets no RPDO for its deadline,
#     sends EMCY 0x8250 and quick-stops, then latches FAULT. On SIGCONT the
#     node does not command again by itself: its supervisor is in FAULT
#     naming 0x8250. servoctl reset, arm, start: the fault reset goes out on
#     the rising enable and the run goes on. On the bus (the bridge's candump
#     log, read with python3-can): from the EMCY to the arm no enable and no
#     fault reset; after the arm the fault reset (0x80), then 0x06, 0x07,
#     0x0F, and the drive's statusword "operation enabled" only then.
#  2. SIGKILL the node: the drive, alone, does the same, and ends itself and
#     the node's private bus.
# Each reaction: torque off within the ramp's time at the drive file's
# deceleration plus the drive's half second, motor speed never above 110 %
# of the limit, current within the drive's maximum.
source "$(dirname "$0")/common.sh"
fail() {
  echo "FAIL: $*" >&2
  [ ! -s "$scratch/ctl_errors" ] || { echo "--- servoctl failures" >&2; cat "$scratch/ctl_errors" >&2; }
  grep -E "servo-node: |servo-can-drive-sim: |servo-can-bridge: " "$scratch/node.log" | tail -n 40 >&2
  exit 1
}
experiment="$SERVO_SOURCE/tests/node/configs/sine_30s.yaml"
can_system_from can_node_sim_realtime node "simulated_drive: {inject: []}" \
  "candump_log: $scratch/bus.log"
system="$scratch/node.yaml"
ctl() { timeout 60 "$SERVO_BIN/servoctl" --system "$system" --discovery-timeout 15 "$@"; }
field() { sed -n "s/^  $2  *//p" "$1"; }
# The supervisor's state as servoctl status reports it ($scratch/status). A
# servoctl that failed is said (exit status, last error line) and run again,
# 3 times at most: a tool's failure is not the node's state.
current_state() {
  local rc
  for _ in 1 2 3; do
    rc=0
    ctl status > "$scratch/status" 2> "$scratch/status.err" || rc=$?
    if [ "$rc" -eq 0 ]; then
      field "$scratch/status" state
      return 0
    fi
    echo "servoctl status exited $rc: $(tail -n 2 "$scratch/status.err" | tr '\n' ' ')" |
      tee -a "$scratch/ctl_errors" >&2
    sleep 1
  done
  return 1
}
state_is() { [ "$(current_state)" = "$1" ]; }
# wait_state STATE TRIES: polls about once a second until STATE is reported.
wait_state() {
  for _ in $(seq 1 "$2"); do
    state_is "$1" && return 0
    sleep 1
  done
  return 1
}

"$SERVO_BIN/servo-node" --system "$system" --experiment "$experiment" --id dsftsc_feso \
  > "$scratch/node.log" 2>&1 &
node_pid=$!
started+=($node_pid)
wait_state RUNNING 40 || fail "the node never reported RUNNING"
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
wait_state FAULT 10 || fail "the node resumed after the freeze without a fault: $(cat "$scratch/status")"
reason=$(field "$scratch/status" 'fault reason')
echo "after the freeze: FAULT, $reason"
case "$reason" in *0x8250*) ;; *) fail "the fault does not name the drive's EMCY 0x8250: $reason" ;; esac
sleep 1
sleep 1
state_is FAULT || fail "the FAULT did not stay latched"
ctl reset > "$scratch/reset" 2>&1 || fail "reset: $(cat "$scratch/reset")"
cat "$scratch/reset"
sleep 1  # reset alone: the drive must stay in FAULT, not enabled
t_arm=$(date +%s.%N)
ctl arm > "$scratch/arm" 2>&1 || fail "arm: $(cat "$scratch/arm")"
ctl start > "$scratch/start" 2>&1 || fail "start: $(cat "$scratch/start")"
wait_state RUNNING 10 || fail "not RUNNING after reset, arm, start: $(cat "$scratch/status")"
sleep 2
state_is RUNNING || fail "the run did not go on after the reset: $(cat "$scratch/status")"
echo "reset, arm, start: RUNNING again"
t_running=$(date +%s.%N)
/usr/bin/python3 - "$scratch/bus.log" "$t_arm" "$t_running" <<'PY' || fail "the bus does not show the reset sequence"
import io, sys
import can
log, t_arm, t_running = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])
node = 1
# The bridge is still writing its log: read its whole lines only.
text = open(log).read()
whole = io.StringIO(text[: text.rfind("\n") + 1])
msgs = [m for m in can.CanutilsLogReader(whole) if m.timestamp <= t_running]
emcy = next((m for m in msgs if m.arbitration_id == 0x80 + node
             and (m.data[0] | m.data[1] << 8) == 0x8250), None)
assert emcy is not None, "no EMCY 0x8250 in the bus log"
after = [m for m in msgs if m.timestamp > emcy.timestamp]
def word(m):
    return m.data[0] | m.data[1] << 8
rpdos = [m for m in after if m.arbitration_id == 0x200 + node]
early = [hex(word(m)) for m in rpdos if m.timestamp < t_arm and (word(m) & 0x80 or word(m) & 0xF == 0xF)]
assert not early, f"an enable or a fault reset before the arm: {early[:5]}"
reset = next((m for m in rpdos if word(m) & 0x80), None)
assert reset is not None and reset.timestamp >= t_arm, "no fault reset after the arm"
words = []
for m in rpdos:
    if m.timestamp >= reset.timestamp and (not words or words[-1] != word(m)):
        words.append(word(m))
assert words[:4] == [0x80, 0x06, 0x07, 0x0F], [hex(w) for w in words[:6]]
first_0f = next(m for m in rpdos if m.timestamp > reset.timestamp and word(m) == 0x0F)
enabled = [m for m in after if m.arbitration_id == 0x180 + node and word(m) & 0x6F == 0x27]
assert enabled, "the drive never reported operation enabled again"
assert not [m for m in enabled if m.timestamp < first_0f.timestamp], \
    "operation enabled before the controlword 0x0F"
print(f"bus: EMCY 0x8250 at {emcy.timestamp:.3f}; no enable or fault reset until the arm at "
      f"{t_arm:.3f} ({len([m for m in rpdos if m.timestamp < t_arm])} RPDOs); then "
      + ", ".join(hex(w) for w in words[:4])
      + f"; operation enabled {enabled[0].timestamp - reset.timestamp:.3f} s after the fault reset")
PY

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
