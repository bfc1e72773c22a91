# servo-foxglove on an address that is not loopback, which it serves over TLS only. Two network
# namespaces of the test's own, joined by a veth pair (10.232.0.1 the rig's host, 10.232.0.2 a
# viewer's), removed at the end. A CA of the test's signs the server's certificate (for
# 10.232.0.1) and a client's; another CA signs nothing the server trusts.
#  - Refused by --check, with file, key and reason: the address without TLS, a key that is not the
#    certificate's, an expired certificate.
#  - wss://, no client certificate asked: Foxglove's client on the viewer's host decodes 300
#    consecutive cycles of rig state and supervisor status, byte for byte the node's trace, while
#    a plain ws:// client and clients that do not trust the CA are refused and logged.
#  - tcpdump on the veth: none of the words every advertise carries ("omgidl", the topics) is in
#    the capture, which does hold the plain client's upgrade request. Control: the same search
#    finds the words in a capture of a plain ws:// session on the rig host's loopback.
#  - tls_client_ca: a client with no certificate, or one from the other CA, is refused; one with
#    the CA's client certificate is served.
source "$(dirname "$0")/common.sh"
command -v tcpdump > /dev/null || fail "tcpdump is missing (deploy/install-deps.sh)"
system=config/system/sim_node_lockstep.yaml
server_ip=10.232.0.1
viewer_ip=10.232.0.2
wss="wss://$server_ip:$port"

# --- Credentials (EC P-256, a day's validity).
pki="$scratch/pki"
mkdir -p "$pki"
ca() {  # ca NAME
  openssl req -x509 -newkey ec -pkeyopt ec_paramgen_curve:P-256 -nodes -days 1 \
    -subj "/CN=servo test $1" -keyout "$pki/$1.key" -out "$pki/$1.crt" 2> /dev/null
}
signed() {  # signed NAME CA DAYS [EXTENSION]
  openssl req -new -newkey ec -pkeyopt ec_paramgen_curve:P-256 -nodes -subj "/CN=servo test $1" \
    -keyout "$pki/$1.key" -out "$pki/$1.csr" 2> /dev/null
  printf '%s\n' "${4:-basicConstraints=CA:FALSE}" > "$pki/$1.ext"
  openssl x509 -req -in "$pki/$1.csr" -CA "$pki/$2.crt" -CAkey "$pki/$2.key" -CAcreateserial \
    -days "$3" -extfile "$pki/$1.ext" -out "$pki/$1.crt" 2> /dev/null
}
ca ca
ca other_ca
signed server ca 1 "subjectAltName=IP:$server_ip"
signed client ca 1 "extendedKeyUsage=clientAuth"
signed stranger other_ca 1 "extendedKeyUsage=clientAuth"
signed expired ca -1 "subjectAltName=IP:$server_ip"

config() {  # config NAME LINES...: $scratch/NAME.yaml
  local name=$1
  shift
  { echo "port: $port"; printf '%s\n' "$@"; } > "$scratch/$name.yaml"
}
config plain_remote "bind_address: $server_ip"
config wrong_key "bind_address: $server_ip" "tls_certificate: $pki/server.crt" \
  "tls_private_key: $pki/client.key"
config expired "bind_address: $server_ip" "tls_certificate: $pki/expired.crt" \
  "tls_private_key: $pki/expired.key"
config tls "send_buffer_kb: 1024" "bind_address: $server_ip" "tls_certificate: $pki/server.crt" \
  "tls_private_key: $pki/server.key"
config mutual "bind_address: $server_ip" "tls_certificate: $pki/server.crt" \
  "tls_private_key: $pki/server.key" "tls_client_ca: $pki/ca.crt"
echo "port: $((port + 1000))" > "$scratch/plain_local.yaml"
fg="$SERVO_BIN/servo-foxglove"
expect_refusal_of "$fg" "plain_remote.yaml: key 'bind_address': '$server_ip' is not loopback" \
  --system "$system" --config "$scratch/plain_remote.yaml" --check
expect_refusal_of "$fg" "wrong_key.yaml: key 'tls_private_key': $pki/client.key is not the key of" \
  --system "$system" --config "$scratch/wrong_key.yaml" --check
expect_refusal_of "$fg" "expired.yaml: key 'tls_certificate': $pki/expired.crt has expired" \
  --system "$system" --config "$scratch/expired.yaml" --check

# --- The two hosts.
ns_rig=servo-fg-rig-$$
ns_viewer=servo-fg-view-$$
veth_viewer=sfv$$
two_hosts "$ns_rig" "sfr$$" "$server_ip" "$ns_viewer" "$veth_viewer" "$viewer_ip"

# serve NAME CONFIG: servo-foxglove in the rig's namespace; its PID in server_pid once it listens.
serve() {
  in_ns "$ns_rig" "$1" "$fg" --system "$system" --config "$scratch/$2.yaml"
  server_pid=$!
  wait_listening "$server_pid" "$scratch/$1.log"
}
# client NS NAME served|refused URL [OPTIONS]: one connection, its outcome checked.
client() {
  local ns=$1 name=$2 outcome=$3 url=$4
  shift 4
  ip netns exec "$ns" timeout 30 node "$here/tls_client.mjs" "$url" "$outcome" "$@" \
    > "$scratch/$name.log" 2>&1 || fail "client $name: not $outcome ($(cat "$scratch/$name.log"))"
  echo "$name: $(cat "$scratch/$name.log")"
}
# clear_words PCAP WORD...: which WORDs are in the capture; 0 when none, 1 when some.
clear_words() {
  python3 - "$@" << 'PY'
import sys
data = open(sys.argv[1], "rb").read()
found = [w for w in sys.argv[2:] if w.encode() in data]
print(f"{len(data)} bytes captured, in clear: {found}")
sys.exit(1 if found else 0)
PY
}
# What every advertise carries: the schemas' encoding and the topics.
server_words=(omgidl servo/rig/state servo/supervisor/status)

# --- wss://, any client that trusts the CA.
in_ns "$ns_viewer" tcpdump_tls tcpdump -i "$veth_viewer" -n -U -w "$scratch/veth.pcap"
tcpdump_pid=$!
sleep 1
serve server_tls tls
ip netns exec "$ns_viewer" env SERVO_LIVE_TLS_CA="$pki/ca.crt" \
  node "$here/check_live.mjs" watch "$wss" "$scratch/received.json" --samples 300 \
  > "$scratch/watch.log" 2>&1 &
watch_pid=$!
started+=("$watch_pid")
wait_subscribed "$watch_pid" 2 "" "$scratch/server_tls.log"
client "$ns_viewer" plain refused "ws://$server_ip:$port"
client "$ns_viewer" untrusted refused "$wss"
client "$ns_viewer" other_ca refused "$wss" --ca "$pki/other_ca.crt"
in_ns "$ns_rig" node "$SERVO_BIN/servo-node" --system "$system" \
  --experiment tests/live/configs/sine_hour.yaml --id dsftsc_feso --trace "$scratch/node.mcap"
node_pid=$!
wait_exit "$watch_pid" 150 || fail "Foxglove's client still runs after 150 s"
wait "$watch_pid" || fail "Foxglove's client's checks failed over wss://"
cat "$scratch/watch.log"
stop_cleanly "$node_pid" servo-node 20
stop_cleanly "$server_pid" servo-foxglove 20
stop_cleanly "$tcpdump_pid" tcpdump 20
[ "$(grep -c "refused $viewer_ip" "$scratch/server_tls.log")" -ge 3 ] ||
  fail "the server did not log the three refused handshakes"
grep "refused $viewer_ip" "$scratch/server_tls.log" | sed 's/^.*servo-foxglove: //'
node "$here/check_live.mjs" compare "$scratch/received.json" "$scratch/node.mcap" ||
  fail "the samples received over wss:// differ from the trace"
clear_words "$scratch/veth.pcap" "${server_words[@]}" ||
  fail "the TLS session carried the advertise in clear"
# In the same capture, the plain client's upgrade request, which it sent in clear.
if clear_words "$scratch/veth.pcap" foxglove.websocket.v1; then
  fail "the capture missed the plain client's request: it cannot show the TLS sessions were not clear"
fi

# Control: a plain ws:// session (the rig host's loopback) shows the words the search looks for.
in_ns "$ns_rig" tcpdump_plain tcpdump -i lo -n -U -w "$scratch/lo.pcap" tcp port $((port + 1000))
tcpdump_pid=$!
sleep 1
serve server_plain plain_local
client "$ns_rig" plain_local served "ws://127.0.0.1:$((port + 1000))"
sleep 1
stop_cleanly "$server_pid" servo-foxglove 20
stop_cleanly "$tcpdump_pid" tcpdump 20
if clear_words "$scratch/lo.pcap" "${server_words[@]}"; then fail "the control: a plain session's capture without the words"; fi

# --- tls_client_ca: only the CA's client certificates.
serve server_mutual mutual
client "$ns_viewer" no_certificate refused "$wss" --ca "$pki/ca.crt"
client "$ns_viewer" stranger refused "$wss" --ca "$pki/ca.crt" --cert "$pki/stranger.crt" \
  --key "$pki/stranger.key"
client "$ns_viewer" with_certificate served "$wss" --ca "$pki/ca.crt" --cert "$pki/client.crt" \
  --key "$pki/client.key"
stop_cleanly "$server_pid" servo-foxglove 20
[ "$(grep -c "refused $viewer_ip" "$scratch/server_mutual.log")" -ge 2 ] ||
  fail "the server did not log the two clients without a certificate of its CA"
grep -q "error" "$scratch/server_tls.log" "$scratch/server_mutual.log" &&
  fail "servo-foxglove logged an error"
echo PASS
