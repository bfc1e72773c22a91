#!/usr/bin/env bash
# servo-foxglove's cost and delay (a benchmark, not a test: the numbers depend on the machine and
# its load). servo-node runs the 30 s sine in real time at 1 kHz (sim_node_realtime); for 1 and
# then 4 clients subscribed to every channel, SECONDS of: the server's CPU (user + system, from
# /proc) per message delivered, and the delay from a cycle's release (the messages' log time,
# the rig's wall clock) to receipt by the client, median and p99 over every message of every
# client. Prints a table. Then PAIRS interleaved pairs of 10 s sines on servo-node in real time
# with servo-foxglove running: one run with no client, one with two clients attached (one reading
# every channel, one that stops reading for STALL seconds, 6 by default), the node's deadline
# misses and latency for each. Prints a second table. A stall long enough to overflow the kernel's
# socket buffers and the server's queue for that client needs a longer run: EXPERIMENT, e.g.
# tests/node/configs/sine_30s.yaml with STALL 20.
#   bash bench/live/foxglove_bench.sh [BUILD_DIR] [SECONDS] [PAIRS] [STALL] [EXPERIMENT]
# Needs tests/live/node_modules (ctest -R live.setup, or npm ci there).
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
bin=${1:-$root/build}/bin
seconds=${2:-10}
pairs=${3:-3}
stall=${4:-6}
experiment=${5:-config/experiments/sine.yaml}
export SERVO_DDS_DOMAIN=${SERVO_DDS_DOMAIN:-199}
export SERVO_LIVE_NODE_MODULES=$root/tests/live/node_modules
[[ -d $SERVO_LIVE_NODE_MODULES/ws ]] || { echo "no $SERVO_LIVE_NODE_MODULES/ws: run ctest -R live.setup" >&2; exit 1; }
out=$(mktemp -d /tmp/servo-foxglove-bench.XXXXXX)
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill -TERM "$p" 2>/dev/null || true; done
  sleep 1
  for p in "${pids[@]}"; do kill -KILL "$p" 2>/dev/null || true; done
  rm -rf "$out"
}
trap cleanup EXIT
cd "$root"
port=$((28000 + SERVO_DDS_DOMAIN))
echo "port: $port" > "$out/foxglove.yaml"
system=config/system/sim_node_realtime.yaml
ticks=$(getconf CLK_TCK)
cpu_s() { awk -v t="$ticks" '{print ($14 + $15) / t}' "/proc/$1/stat"; }

measure() {  # measure CLIENTS: one table row
  local clients=$1
  "$bin/servo-foxglove" --system "$system" --config "$out/foxglove.yaml" > "$out/foxglove_$clients.log" 2>&1 &
  local server=$!
  pids+=("$server")
  for _ in $(seq 1 100); do grep -q "ws://" "$out/foxglove_$clients.log" && break; sleep 0.1; done
  "$bin/servo-node" --system "$system" --experiment tests/node/configs/sine_30s.yaml \
    --id dsftsc_feso > "$out/node_$clients.log" 2>&1 &
  local node=$!
  pids+=("$node")
  sleep 3  # started, past its handshake
  local c=() i
  for i in $(seq 1 "$clients"); do
    node bench/live/latency_client.mjs "ws://127.0.0.1:$port" "$seconds" > "$out/client_${clients}_$i.json" &
    c+=("$!")
  done
  sleep 1
  local cpu0 cpu1
  cpu0=$(cpu_s "$server")
  for p in "${c[@]}"; do wait "$p"; done
  cpu1=$(cpu_s "$server")
  kill -TERM "$node" "$server"
  wait "$node" || true
  wait "$server" || true
  python3 - "$out" "$clients" "$cpu0" "$cpu1" "$seconds" <<'PY'
import json, sys
out, clients, cpu0, cpu1, seconds = sys.argv[1], int(sys.argv[2]), float(sys.argv[3]), float(sys.argv[4]), float(sys.argv[5])
rows = [json.loads(open(f"{out}/client_{clients}_{i}.json").read()) for i in range(1, clients + 1)]
messages = sum(r["messages"] for r in rows)
median = max(r["median_us"] for r in rows)
p99 = max(r["p99_us"] for r in rows)
print(f"| {clients} | {messages} | {messages / seconds / clients:.0f} | {(cpu1 - cpu0) / messages * 1e6:.2f} | "
      f"{(cpu1 - cpu0) / seconds * 100:.1f} | {median:.0f} | {p99:.0f} |")
PY
}

echo "| clients | messages delivered | per client per s | server CPU per message (us) | server CPU (%) | release -> receipt median (us, worst client) | p99 (us, worst client) |"
echo "|---|---|---|---|---|---|---|"
measure 1
measure 4

node_run() {  # node_run LABEL CLIENTS(0|2): one table row
  local label=$1 clients=$2
  "$bin/servo-foxglove" --system "$system" --config "$out/foxglove.yaml" > "$out/fg_$label.log" 2>&1 &
  local server=$!
  pids+=("$server")
  for _ in $(seq 1 100); do grep -q "ws://" "$out/fg_$label.log" && break; sleep 0.1; done
  local c=() p
  if ((clients > 0)); then
    node bench/live/latency_client.mjs "ws://127.0.0.1:$port" $((stall + 6)) > "$out/lat_$label.json" &
    c+=("$!")
    node tests/live/stalled_client.mjs "ws://127.0.0.1:$port" "$stall" > "$out/stall_$label.log" 2>&1 &
    c+=("$!")
    sleep 1
  fi
  "$bin/servo-node" --system "$system" --experiment "$experiment" \
    --id dsftsc_feso > "$out/node_$label.log" 2>&1 || true
  for p in "${c[@]}"; do wait "$p" || true; done
  kill -TERM "$server"
  wait "$server" || true
  python3 - "$out" "$label" "$clients" <<'PY'
import json, re, sys
out, label, clients = sys.argv[1:4]
node, fg = open(f"{out}/node_{label}.log").read(), open(f"{out}/fg_{label}.log").read()
m = re.findall(r"(\d+) deadline misses in (\d+) cycles, (\d+) loop overruns; release-to-command latency "
               r"min ([\d.]+) median ([\d.]+) p99 ([\d.]+) p99.9 ([\d.]+) max ([\d.]+) us", node)
d = re.findall(r"dropped (\d+)", fg)
# Each client's own drops, from the server's line as it leaves: "client ADDRESS:PORT
# disconnected (N dropped in its queues)", told apart by the port each client printed.
own = {p: int(n) for p, n in re.findall(r"client [\d.]+:(\d+) \w+ \((\d+) dropped in its queues\)", fg)}
def drops_of(port):
    return str(own.get(str(port), "?")) if port else "-"
stalled_port = reader_port = None
if clients != "0":
    stalled_port = next((l.split()[1] for l in open(f"{out}/stall_{label}.log") if l.startswith("port ")), None)
    reader_port = json.loads(open(f"{out}/lat_{label}.json").read()).get("local_port")
if not m:
    print(f"| {label} | {clients} | no latency line in the node's log | | | | |")
else:
    misses, cycles, _, lo, med, p99, p999, hi = m[-1]
    print(f"| {label} | {clients} | {misses} of {cycles} | {med} / {p99} / {hi} | {d[-1] if d else '-'} | "
          f"{drops_of(stalled_port)} | {drops_of(reader_port)} |")
PY
}

echo
echo "| run | clients | node deadline misses | node latency median / p99 / max (us) | server drops | the stalled client's | the reading client's |"
echo "|---|---|---|---|---|---|---|"
for i in $(seq 1 "$pairs"); do
  if ((i % 2)); then
    node_run "pair$i-none" 0
    node_run "pair$i-two" 2
  else
    node_run "pair$i-two" 2
    node_run "pair$i-none" 0
  fi
done
