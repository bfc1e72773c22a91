# servo-node in real time (a 30 s sine, room for servoctl's discoveries;
# dsftsc_feso with the pid fallback) and
# the tools around it: servo-recorder records every topic (Foxglove's
# readers open the file), servoctl status, switch and echo work, and a
# subscriber that stalls for 2 s (SIGSTOP) costs the cycle nothing: the
# cycle runs on through the stall at its rate, and its deadline misses
# across the stall stay within what this VM's hypervisor alone causes. A
# cycle that waited for the subscriber would miss every cycle of the 2 s;
# the VM's steal time alone made 1-7 % of the cycles of such a window late
# here (cyclictest at the same priority, doing nothing, misses too: see
# bench/node/realtime_node.sh), so the bound is a quarter of them.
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

# The stalled subscriber: an echo that stops reading for 2 s.
"$SERVO_BIN/servoctl" --system "$system" --discovery-timeout 15 echo servo/rig/state \
  --count 1000000 > "$scratch/stalled.out" 2>&1 &
stalled=$!
started+=($stalled)
for _ in $(seq 1 100); do [ -s "$scratch/stalled.out" ] && break; sleep 0.1; done
[ -s "$scratch/stalled.out" ] || fail "the subscriber never received"
ctl status > "$scratch/before" || fail "status before the stall"
kill -STOP "$stalled"
sleep 2
kill -CONT "$stalled"
sleep 0.5
ctl status > "$scratch/after" || fail "status after the stall"
before=$(field "$scratch/before" 'deadline misses')
after=$(field "$scratch/after" 'deadline misses')
status_cycle() { sed -n 's/^supervisor status at cycle \([0-9]*\) .*/\1/p' "$1"; }
cycles=$(($(status_cycle "$scratch/after") - $(status_cycle "$scratch/before")))
echo "across the stall: $cycles cycles, deadline misses $before before it, $after after it"
# The stall and the two status calls span at least 2.5 s of 1 ms cycles.
[ "$cycles" -ge 2250 ] || fail "the cycle did not run on through the stall: $cycles cycles"
[ $((4 * (after - before))) -lt "$cycles" ] ||
  fail "the stalled subscriber cost $((after - before)) deadline misses in $cycles cycles"
kill -TERM "$stalled"

wait_exit "$node_pid" 60 || fail "the node did not finish the experiment"
wait "$node_pid" || fail "servo-node exited non-zero"
grep "deadline misses in" "$scratch/node.log"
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
