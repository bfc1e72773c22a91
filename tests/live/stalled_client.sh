# A client that stops reading for 5 s while servo-node runs in lockstep and the server serves it
# every channel: the server's drop counter rises in STATUS= and in its log, its memory stays
# bounded (its queues, not the backlog), the client is not closed and is served again after.
source "$(dirname "$0")/common.sh"
system=config/system/sim_node_lockstep.yaml
python3 "$here/notify_listener.py" "$scratch/notify.sock" "$scratch/notify.txt" &
started+=("$!")
for _ in $(seq 1 50); do [ -S "$scratch/notify.sock" ] && break; sleep 0.1; done
export NOTIFY_SOCKET="$scratch/notify.sock"
start_foxglove "$system" "stream_queue_depth: 200" "send_buffer_kb: 256"
unset NOTIFY_SOCKET
"$SERVO_BIN/servo-node" --system "$system" --experiment tests/live/configs/sine_120s.yaml \
  --id dsftsc_feso > "$scratch/node.log" 2>&1 &
node_pid=$!
started+=("$node_pid")
# The server's resident memory, every 200 ms: "ms_since_epoch kB".
( while kill -0 "$foxglove_pid" 2>/dev/null; do
    echo "$(date +%s%3N) $(awk '/^VmRSS/ {print $2}' "/proc/$foxglove_pid/status" 2>/dev/null)"
    sleep 0.2
  done ) > "$scratch/rss.txt" &
started+=("$!")
timeout 60 node "$here/stalled_client.mjs" "$url" 5 > "$scratch/client.log" 2>&1 ||
  fail "the stalled client"
cat "$scratch/client.log"
sleep 1.2  # one more STATUS= after the client's end
kill -0 "$node_pid" 2>/dev/null || fail "servo-node ended before the check did: the run was too short"
python3 - "$scratch" <<'PY'
import re, sys
root = sys.argv[1]
phase = {l.split()[0]: int(l.split()[1]) for l in open(f"{root}/client.log") if l[:1].isalpha()}
rss = [tuple(map(int, l.split())) for l in open(f"{root}/rss.txt") if len(l.split()) == 2]
status = []
for line in open(f"{root}/notify.txt"):
    ms, text = line.split(" ", 1)
    m = re.search(r"dropped (\d+)", text)
    if text.startswith("STATUS=") and m:
        status.append((int(ms), int(m.group(1)), text.strip()))
assert status, "no STATUS= with a drop count"
before = [d for ms, d, _ in status if ms <= phase["stalled"]]
after = [d for ms, d, _ in status if ms >= phase["resumed"]]
assert before and after, (before, after)
assert after[-1] > before[-1], f"the drop counter did not rise: {before[-1]} -> {after[-1]}"
# Memory: from 1 s into the stall to its end the queues are full and stay so.
settled = [kb for ms, kb in rss if phase["stalled"] + 1000 <= ms <= phase["resumed"]]
start = [kb for ms, kb in rss if ms <= phase["stalled"]]
assert settled and start, "no RSS samples in the stall"
growth = max(settled) - settled[0]
print(f"drops in STATUS=: {before[-1]} before the stall, {after[-1]} after it")
print(f"server RSS: {start[-1]} kB before the stall, {settled[0]} kB 1 s in, at most "
      f"{max(settled)} kB until its end (+{growth} kB over 4 s)")
print(f"last STATUS=: {status[-1][2]}")
assert growth < 4096, f"the server's memory grew {growth} kB in 4 s of stall"
PY
grep -q "reads slower than the bus, dropped" "$scratch/foxglove.log" || fail "no drop in the log"
grep "reads slower than the bus" "$scratch/foxglove.log" | head -2
stop_foxglove
echo PASS
