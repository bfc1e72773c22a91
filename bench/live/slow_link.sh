#!/usr/bin/env bash
# servo-foxglove to a viewer behind a slow link (a benchmark: the figures depend on the machine).
# Two network namespaces of its own joined by a veth pair (10.233.0.1 the rig's host, 10.233.0.2
# the viewer's), the rig side's egress limited to RATE_KBIT by a token bucket (tc tbf), removed
# at the end. servo-node runs the 30 s sine in real time; servo-foxglove serves it over wss:// (a
# throwaway CA) with servo/rig/state also decimated to 50 Hz; one client subscribes to
# servo/rig/state at full rate, servo/supervisor/status (keep-latest) and
# servo/rig/state/minmax_50hz, and measures for SECONDS each topic's rate and delay (release to
# receipt). Three runs: send_buffer_kb SEND_BUFFER_A (default 1024, the old bound) and every
# topic; SEND_BUFFER_B (default 16, the server's default) and every topic; SEND_BUFFER_B
# and only the state and decimated topics, what a viewer on a slow link should take. What waits
# in front of the link (websocketpp's buffer, the kernel's unsent bytes) is out of the
# per-channel queues' reach. Prints a table. Needs root, tc, and tests/live/node_modules.
#   [SEND_BUFFER_A=KB] [SEND_BUFFER_B=KB] bash bench/live/slow_link.sh [BUILD_DIR] [RATE_KBIT] [SECONDS]
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
bin=${1:-$root/build}/bin
rate=${2:-2000}
seconds=${3:-15}
export SERVO_DDS_DOMAIN=${SERVO_DDS_DOMAIN:-199}
export SERVO_LIVE_NODE_MODULES=$root/tests/live/node_modules
[[ -d $SERVO_LIVE_NODE_MODULES/ws ]] || { echo "no $SERVO_LIVE_NODE_MODULES/ws: run ctest -R live.setup" >&2; exit 1; }
out=$(mktemp -d /tmp/servo-slow-link.XXXXXX)
ns_rig=servo-sl-rig-$$
ns_view=servo-sl-view-$$
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill -TERM "$p" 2>/dev/null || true; done
  sleep 1
  for p in "${pids[@]}"; do kill -KILL "$p" 2>/dev/null || true; done
  ip netns del "$ns_rig" 2>/dev/null || true
  ip netns del "$ns_view" 2>/dev/null || true
  rm -rf "$out"
}
trap cleanup EXIT
cd "$root"
port=$((28000 + SERVO_DDS_DOMAIN))
server_ip=10.233.0.1
system=config/system/sim_node_realtime.yaml

openssl req -x509 -newkey ec -pkeyopt ec_paramgen_curve:P-256 -nodes -days 1 -subj "/CN=bench ca" \
  -keyout "$out/ca.key" -out "$out/ca.crt" 2>/dev/null
openssl req -new -newkey ec -pkeyopt ec_paramgen_curve:P-256 -nodes -subj "/CN=bench server" \
  -keyout "$out/server.key" -out "$out/server.csr" 2>/dev/null
echo "subjectAltName=IP:$server_ip" > "$out/server.ext"
openssl x509 -req -in "$out/server.csr" -CA "$out/ca.crt" -CAkey "$out/ca.key" -CAcreateserial \
  -days 1 -extfile "$out/server.ext" -out "$out/server.crt" 2>/dev/null

ip netns add "$ns_rig"
ip netns add "$ns_view"
ip link add "sl$$r" type veth peer name "sl$$v"
ip link set "sl$$r" netns "$ns_rig"
ip link set "sl$$v" netns "$ns_view"
for host in "$ns_rig:sl$$r:$server_ip" "$ns_view:sl$$v:10.233.0.2"; do
  IFS=: read -r ns dev address <<< "$host"
  ip netns exec "$ns" sysctl -qw net.ipv6.conf.all.disable_ipv6=1
  ip -n "$ns" addr add "$address/24" dev "$dev"
  ip -n "$ns" link set "$dev" up
  ip -n "$ns" link set lo up
done
# The slow link: what leaves the rig's host for the viewer, at RATE_KBIT, 50 ms of queue.
ip netns exec "$ns_rig" tc qdisc add dev "sl$$r" root tbf rate "${rate}kbit" burst 32kbit latency 50ms

run() {  # run LABEL full|slim [EXTRA YAML LINES]: one table row
  local label=$1 topics=(servo/supervisor/status servo/rig/state/minmax_50hz)
  [[ $2 == full ]] && topics=(servo/rig/state "${topics[@]}")
  local key=${label//[^a-zA-Z0-9]/_}
  shift 2
  {
    echo "bind_address: $server_ip"
    echo "port: $port"
    echo "tls_certificate: $out/server.crt"
    echo "tls_private_key: $out/server.key"
    echo "decimate:"
    echo "  - {topic: servo/rig/state, rate_hz: 50}"
    printf '%s\n' "$@"
  } > "$out/$key.yaml"
  ip netns exec "$ns_rig" env SERVO_DDS_DOMAIN="$SERVO_DDS_DOMAIN" "$bin/servo-foxglove" \
    --system "$system" --config "$out/$key.yaml" > "$out/fg_$key.log" 2>&1 &
  local server=$!
  pids+=("$server")
  for _ in $(seq 1 100); do grep -q "wss://" "$out/fg_$key.log" && break; sleep 0.1; done
  ip netns exec "$ns_rig" env SERVO_DDS_DOMAIN="$SERVO_DDS_DOMAIN" "$bin/servo-node" \
    --system "$system" --experiment tests/node/configs/sine_30s.yaml --id dsftsc_feso \
    > "$out/node_$key.log" 2>&1 &
  local node=$!
  pids+=("$node")
  sleep 3
  ip netns exec "$ns_view" env SERVO_LIVE_NODE_MODULES="$SERVO_LIVE_NODE_MODULES" \
    SERVO_LIVE_TLS_CA="$out/ca.crt" node bench/live/topic_delay_client.mjs \
    "wss://$server_ip:$port" "$seconds" "${topics[@]}" > "$out/client_$key.json"
  kill -TERM "$node" "$server"
  wait "$node" || true
  wait "$server" || true
  python3 - "$out" "$key" "$label" <<'PY'
import json, re, sys
out, key, label = sys.argv[1:4]
c = json.loads(open(f"{out}/client_{key}.json").read())
fg = open(f"{out}/fg_{key}.log").read()
stop = [l for l in fg.splitlines() if "stopping;" in l]
drops = dict(re.findall(r"(servo/[\w/]+) (\d+)", stop[-1].split("dropped", 1)[1])) if stop else {}
def delays(t):
    r = c.get(t)
    if r is None:
        return "- | -"
    return f"{r['per_s']:.0f} | {r['median_ms']:.0f} / {r['p99_ms']:.0f} / {r['max_ms']:.0f}"
mm = c["servo/rig/state/minmax_50hz"]
full = "servo/rig/state" in c
print(f"| {label} | {delays('servo/rig/state')} | {drops.get('servo/rig/state', '0') if full else '-'} | "
      f"{delays('servo/supervisor/status')} | {delays('servo/rig/state/minmax_50hz')} | "
      f"{mm.get('intervals_missing', '-')} |")
PY
}

echo "link: ${rate} kbit/s (tc tbf, 50 ms of queue), ${seconds} s measured"
echo
echo "| buffers, subscription | rig/state per s | its delay median / p99 / max (ms) | its drops | supervisor/status per s | its delay median / p99 / max (ms) | minmax_50hz per s | its delay median / p99 / max (ms) | 50 Hz intervals missing |"
echo "|---|---|---|---|---|---|---|---|---|"
run "${SEND_BUFFER_A:-1024} kB, every topic" full "send_buffer_kb: ${SEND_BUFFER_A:-1024}"
run "${SEND_BUFFER_B:-16} kB, every topic" full "send_buffer_kb: ${SEND_BUFFER_B:-16}"
run "${SEND_BUFFER_B:-16} kB, decimated and state only" slim "send_buffer_kb: ${SEND_BUFFER_B:-16}"
