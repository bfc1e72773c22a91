# servo-node in real time (a 30 s sine, room for servoctl's discoveries;
# dsftsc_feso with the pid fallback) and
# the tools around it: servo-recorder records every topic (Foxglove's
# readers open the file), servoctl status, switch and echo work, and a
# subscriber that stalls for 2 s (SIGSTOP) never holds the cycle: no cycle
# across the stall takes as much as 1 s (a cycle that waited would take the
# 2 s), and the cycle runs on through it; nor do 10 readers joining at once.
source "$(dirname "$0")/common.sh"
system=config/system/sim_node_realtime.yaml
experiment="$configs/sine_30s.yaml"
ctl() { timeout 60 "$SERVO_BIN/servoctl" --system "$system" --discovery-timeout 15 "$@"; }
field() { sed -n "s/^  $2  *//p" "$1"; }

"$SERVO_BIN/servo-recorder" --system "$system" --experiment "$experiment" \
  --out "$scratch/recorded.mcap" > "$scratch/recorder.log" 2>&1 &
recorder=$!
started+=($recorder)
"$SERVO_BIN/servo-node" --system "$system" --experiment "$experiment" --id dsftsc_feso \
  --wait-for recorder > "$scratch/node.log" 2>&1 &
node_pid=$!
started+=($node_pid)

# Bounded: the node is RUNNING within 40 s.
for _ in $(seq 1 40); do
  ctl status > "$scratch/status" 2>/dev/null && [ "$(field "$scratch/status" state)" = RUNNING ] && break
  sleep 1
done
[ "$(field "$scratch/status" state)" = RUNNING ] || fail "the node never reported RUNNING"
[ "$(field "$scratch/status" 'active controller')" = dsftsc_feso ] || fail "active controller"
cat "$scratch/status"

ctl switch pid > "$scratch/switch" 2>&1 || fail "switch: $(cat "$scratch/switch")"
grep -q "^switch: controller pid active at cycle" "$scratch/switch" || fail "switch not confirmed"
ctl echo servo/rig/state --count 3 > "$scratch/echo"
[ "$(grep -Ec '^cycle=[0-9]+ time_s=' "$scratch/echo")" = 3 ] || fail "echo did not print 3 RigStates"

# The stalled subscriber: an echo that stops reading for 2 s. A watcher
# that keeps reading prints every RigState it gets, with the cycle's
# release-to-command latency and the node's deadline misses so far.
"$SERVO_BIN/servoctl" --system "$system" --discovery-timeout 15 echo servo/rig/state \
  --count 1000000 > "$scratch/stalled.out" 2>&1 &
stalled=$!
started+=($stalled)
"$SERVO_BIN/servoctl" --system "$system" --discovery-timeout 15 echo servo/rig/state \
  --count 1000000 > "$scratch/watcher.out" 2>&1 &
watcher=$!
started+=($watcher)
for _ in $(seq 1 150); do
  [ -s "$scratch/stalled.out" ] && [ -s "$scratch/watcher.out" ] && break
  sleep 0.1
done
[ -s "$scratch/stalled.out" ] || fail "the subscriber never received"
[ -s "$scratch/watcher.out" ] || fail "the watcher never received"
sleep 2.5  # a window without a stall, to compare with
ctl status > "$scratch/before" || fail "status before the stall"
kill -STOP "$stalled"
sleep 2
kill -CONT "$stalled"
sleep 0.5
ctl status > "$scratch/after" || fail "status after the stall"
after_s=$(date +%s.%N)
# Ten readers joining at once, each a new participant (issue 13: a tool that
# joins never stalls a control thread): the cycle writes to no DDS entity,
# so their discovery and matching cannot hold it. For the per-process
# composition see faults.readers.realtime and bench/faults/readers_join.py.
joiners=()
for _ in $(seq 1 10); do
  "$SERVO_BIN/servoctl" --system "$system" --discovery-timeout 15 echo servo/rig/state \
    --count 1000000 > /dev/null 2>&1 &
  joiners+=($!)
  started+=($!)
done
sleep 3
ctl status > "$scratch/joined" || fail "status after the readers joined"
joined_s=$(date +%s.%N)
kill -TERM "$stalled" "$watcher" "${joiners[@]}"
status_cycle() { sed -n 's/^supervisor status at cycle \([0-9]*\) .*/\1/p' "$1"; }
# A cycle that waited for the stalled reader would take the 2 s of the
# stall; this VM's hypervisor alone makes single cycles up to ~11 ms late
# (bench/node/realtime_node.sh), and its misses vary by the hour, so the
# misses across the stall are printed beside those of the window before it,
# not bounded.
python3 - "$scratch/watcher.out" "$(status_cycle "$scratch/before")" \
  "$(status_cycle "$scratch/after")" "$(status_cycle "$scratch/joined")" "$after_s" "$joined_s" \
  <<'PY' || fail "a stalled subscriber or joining readers held the cycle"
import re, sys
path, before, after, joined = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), int(sys.argv[4])
wall = float(sys.argv[6]) - float(sys.argv[5])  # between the two statuses' answers
rows = {}
for line in open(path):
    m = re.match(r"cycle=(\d+) .*deadline_misses=(\d+) command_latency_us=([-0-9.e+]+)", line)
    if m:
        rows[int(m.group(1))] = (int(m.group(2)), float(m.group(3)))
span = after - before
def window(lo, hi):
    seen = sorted(c for c in rows if lo <= c <= hi)
    if len(seen) < 2:
        sys.exit(f"the watcher saw {len(seen)} RigStates of cycles {lo}-{hi}")
    worst = max(rows[c][1] for c in seen)
    misses = rows[seen[-1]][0] - rows[seen[0]][0]
    return len(seen), worst, misses
n0, worst0, misses0 = window(before - span, before)
n1, worst1, misses1 = window(before, after)
print(f"before the stall: cycles {before - span}-{before}, {n0} seen, {misses0} deadline "
      f"misses, worst latency {worst0:.0f} us")
print(f"across the stall: cycles {before}-{after}, {n1} seen, {misses1} deadline misses, "
      f"worst latency {worst1:.0f} us")
if span < 2000:
    sys.exit(f"only {span} cycles across a 2 s stall: the cycle did not run on through it")
if n1 < span // 2:
    sys.exit(f"the watcher saw only {n1} of the {span} cycles across the stall")
if worst1 >= 1e6:
    sys.exit(f"a cycle across the stall took {worst1:.0f} us: it waited")
n2, worst2, misses2 = window(after, joined)
print(f"10 readers joining: cycles {after}-{joined}, {n2} seen, {misses2} deadline misses, "
      f"worst latency {worst2:.0f} us")
# Half the period's rate: a loop the joins held ran at 274-358 cycles a
# second (the per-process composition, bench/faults/readers_join.py).
rate = (joined - after) / wall
print(f"10 readers joining: {rate:.0f} cycles a second over {wall:.1f} s")
if rate < 500:
    sys.exit(f"{rate:.0f} cycles a second while 10 readers joined: they held the cycle")
if n2 < (joined - after) // 2:
    sys.exit(f"the watcher saw only {n2} of the {joined - after} cycles while readers joined")
if worst2 >= 1e6:
    sys.exit(f"a cycle while readers joined took {worst2:.0f} us: it waited")
PY

wait_exit "$node_pid" 60 || fail "the node did not finish the experiment"
wait "$node_pid" || fail "servo-node exited non-zero"
grep "deadline misses in" "$scratch/node.log"
# What the publisher thread could not publish in time is dropped and counted,
# never waited for: the count is part of the node's last word.
grep "cycles dropped from the topics" "$scratch/node.log" || fail "the node reported no drop count"
kill -TERM "$recorder"
wait_exit "$recorder" 20 || fail "the recorder did not stop"
wait "$recorder" || fail "servo-recorder exited non-zero"
check_stream "$scratch/recorded.mcap" > "$scratch/stream.json" || fail "the recording does not read"
python3 - "$scratch/stream.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
topics = set(s["topics"])
want = {"servo/rig/state", "servo/reference", "servo/observer/estimate", "servo/rig/command",
        "servo/supervisor/status", "servo/controller/dsftsc_feso/output",
        "servo/controller/pid/output"}
assert want <= topics, want - topics
assert s["complete"], s
counts = {t: v["count"] for t, v in s["topics"].items()}
assert min(counts[t] for t in want) > 10000, counts
print("recorded:", counts)
PY
echo PASS
