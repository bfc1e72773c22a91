# servo-node hosting the CAN drive bridge in lockstep (can_node_sim_lockstep),
# its simulated drive showing a fault of its own: EMCY 0x2310 (continuous
# over current) at SYNC 1500, the drive then in FAULT. End to end, through
# servo-launch: the supervisor FAULTs naming 0x2310 within 2 cycles of that
# SYNC's cycle, the run's metrics carry the fault time, and on the bus, from the
# EMCY on, the bridge commands zero torque and never a fault reset (no
# operator asked for one), while the drive reports FAULT to the end.
source "$(dirname "$0")/common.sh"
experiment="$SERVO_SOURCE/tests/node/configs/sine_3s.yaml"
fault_sync=1500
can_system_from can_node_sim_lockstep node "simulated_drive: {inject: [overcurrent@$fault_sync]}" \
  "candump_log: $scratch/bus.log"
timeout 600 "$SERVO_BIN/servo-launch" --system "$scratch/node.yaml" \
  --experiment "$experiment" --out "$scratch/run" --controllers dsftsc_feso \
  > "$scratch/launch.log" 2>&1 || true
/usr/bin/python3 - "$scratch" "$fault_sync" <<'PY'
import glob, json, re, sys
import can
scratch, n = sys.argv[1], int(sys.argv[2])
period = 0.001
logs = "".join(open(f).read() for f in [f"{scratch}/launch.log"] + glob.glob(f"{scratch}/run/*.log"))
faults = re.findall(r"FAULT at cycle (\d+): (.*)", logs)
assert faults, "no FAULT logged:\n" + logs[-3000:]
cycle, reason = int(faults[0][0]), faults[0][1]
# SYNC 1 goes out at cycle 0: SYNC n is cycle n - 1's.
print(f"supervisor FAULT at cycle {cycle} (EMCY at SYNC {n}, cycle {n - 1}'s): {reason}")
assert "0x2310" in reason, reason
assert 0 <= cycle - (n - 1) <= 2, (cycle, n)
m = json.load(open(f"{scratch}/run/metrics.json"))["controllers"]["dsftsc_feso"]
print(f"metrics: fault_time_s {m['fault_time_s']}")
assert abs(m["fault_time_s"] - cycle * period) <= 2 * period, m["fault_time_s"]

node = 1
msgs = list(can.LogReader(f"{scratch}/bus.log"))
emcy = [i for i, f in enumerate(msgs) if f.arbitration_id == 0x80 + node and len(f.data) == 8]
assert emcy, "no EMCY on the bus"
code = msgs[emcy[0]].data[0] | msgs[emcy[0]].data[1] << 8
print(f"EMCY 0x{code:04X} on the bus, frame {emcy[0]} of {len(msgs)}")
assert code == 0x2310, hex(code)
after = msgs[emcy[0] + 1:]
rpdos = [f for f in after if f.arbitration_id == 0x200 + node]
status = [f.data[0] | f.data[1] << 8 for f in after if f.arbitration_id == 0x180 + node]
# Skip what was already on its way in the EMCY's cycle and the next.
syncs = [i for i, f in enumerate(after) if f.arbitration_id == 0x80 and len(f.data) == 0]
settled = after[syncs[2]:] if len(syncs) > 2 else []
late = [f for f in settled if f.arbitration_id == 0x200 + node]
torques = [int.from_bytes(f.data[2:4], "little", signed=True) for f in late]
resets = [f for f in rpdos if (f.data[0] | f.data[1] << 8) & 0x80]
print(f"after the EMCY: {len(rpdos)} RPDOs, {len(late)} from the second SYNC on, "
      f"max |target torque| {max(map(abs, torques), default=0)} per mille, "
      f"{len(resets)} fault resets; {len(status)} statuswords, FAULT in "
      f"{sum(1 for s in status if s & 0x08)}")
assert len(late) > 1000, len(late)
assert all(t == 0 for t in torques), torques[:20]
assert not resets, "a fault reset nobody asked for"
assert status and all(s & 0x08 for s in status[2:]), [hex(s) for s in status[:10]]
PY
echo PASS
