# Two hosts with DDS Security on: two network namespaces joined by a veth pair
# (10.231.0.1 and .2, inside the namespaces only). The rig runs in one, the
# observer, both controllers, the supervisor and a collector in the other,
# over config/dds/lan_profile.xml (UDPv4 unicast on the veth only).
#  - ENCRYPT: the sine in lockstep gives servo-experiment's load position at
#    every cycle (|diff| <= 1e-12 rad), and a tcpdump on the veth holds none of
#    the RigState samples' bytes in clear, and no packet to another address;
#  - SIGN (control): the same search finds them, so the search can fail.
# The namespaces are removed at the end, always.
source "$(dirname "$0")/common.sh"
: "${SECURITY_PROBE:?}"
command -v tcpdump > /dev/null || fail "tcpdump is missing (deploy/install-deps.sh)"
experiment=tests/services/configs/sine_short.yaml
cycles=6000
credentials "$scratch/cred"
"$SERVO_BIN/servo-experiment" --config "$experiment" --out "$scratch/inproc" --quiet

ns_rig=servo-rig-$$
ns_ctl=servo-ctl-$$
veth_rig=svr$$
veth_ctl=svc$$
two_hosts "$ns_rig" "$veth_rig" 10.231.0.1 "$ns_ctl" "$veth_ctl" 10.231.0.2

# host_system HOST PROTECTION OUT: config/system/lan_HOST_host.yaml with this
# test's credentials.
host_system() {
  sed -E -e "s#: (\.\./[^ ]*)#: $SERVO_SOURCE/config/system/\1#" \
    -e "s#^  directory: .*#  directory: $scratch/cred#" -e "s#^  protection: .*#  protection: $2#" \
    -e "s#^startup_timeout_s: .*#startup_timeout_s: 300#" -e "s#^lockstep_timeout_s: .*#lockstep_timeout_s: 60#" \
    "config/system/lan_$1_host.yaml" > "$3"
}

# run PROTECTION: one lockstep run across the namespaces, captured on the veth.
run() {
  local p=$1 rig_sys="$scratch/rig_$1.yaml" ctl_sys="$scratch/ctl_$1.yaml" collector code
  host_system rig "$p" "$rig_sys"
  host_system control "$p" "$ctl_sys"
  in_ns "$ns_ctl" "tcpdump_$p" tcpdump -i "$veth_ctl" -n -U -w "$scratch/veth_$p.pcap"
  sleep 1
  in_ns "$ns_rig" "rig_$p" "$SERVO_BIN/servo-rig-sim" --system "$rig_sys" --experiment "$experiment" --wait-for collector
  in_ns "$ns_ctl" "observer_$p" "$SERVO_BIN/servo-observer" --system "$ctl_sys" --experiment "$experiment"
  for id in dsftsc_feso pid; do
    in_ns "$ns_ctl" "controller_${id}_$p" "$SERVO_BIN/servo-controller" --system "$ctl_sys" --experiment "$experiment" --id $id
  done
  in_ns "$ns_ctl" "supervisor_$p" "$SERVO_BIN/servo-supervisor" --system "$ctl_sys" --experiment "$experiment" --id dsftsc_feso
  ip netns exec "$ns_ctl" env SERVO_DDS_DOMAIN="$SERVO_DDS_DOMAIN" timeout 400 \
    "$SECURITY_PROBE" collect "$ctl_sys" launch $cycles "$scratch/collected_$p.csv" 360 \
    > "$scratch/collector_$p.out" 2> "$scratch/collector_$p.log" &
  collector=$!
  started+=($collector)
  set +e
  wait $collector
  code=$?
  set -e
  cat "$scratch/collector_$p.out"
  [ $code = 0 ] || fail "$p: the collector did not receive cycle $((cycles - 1)) (exit $code)"
  sleep 1  # the last packets into the capture
  stop_started
  grep -q "DDS Security with $scratch/cred/governance_$p.p7s" "$scratch/rig_$p.log" ||
    fail "$p: the rig did not report DDS Security"
}

echo "== ENCRYPT across the veth pair"
run encrypt
python3 - "$scratch" "$cycles" <<'PY'
import csv, sys
root, cycles = sys.argv[1], int(sys.argv[2])
ref = [float(r["load_position"]) for r in csv.DictReader(open(f"{root}/inproc/dsftsc_feso.csv"))]
got = {int(r["cycle"]): float(r["load_position"]) for r in csv.DictReader(open(f"{root}/collected_encrypt.csv"))}
assert len(ref) == cycles, len(ref)
assert sorted(got) == list(range(cycles)), f"collected {len(got)} distinct cycles of {cycles}"
worst = max(abs(ref[k] - got[k]) for k in range(cycles))
assert worst <= 1e-12, f"load position differs by {worst} rad"
print(f"two hosts, ENCRYPT: {cycles} cycles, max |diff| to servo-experiment {worst:.3g} rad")
PY

# samples_in_clear PCAP CSV: how many of 60 known RigState load positions
# (little-endian doubles, as CDR puts them on the wire) appear in the capture.
samples_in_clear() {
  python3 - "$1" "$2" <<'PY'
import csv, struct, sys
capture = open(sys.argv[1], "rb").read()
rows = list(csv.DictReader(open(sys.argv[2])))
known = [struct.pack("<d", float(rows[k]["load_position"])) for k in range(50, len(rows), 100)][:60]
assert len(known) == 60 and len(capture) > 100000, (len(known), len(capture))
print(sum(1 for b in known if b in capture))
PY
}
# only_the_pair PCAP: every packet is IPv4 between the two addresses (UDP, ICMP
# port unreachable) or ARP.
only_the_pair() {
  tcpdump -r "$1" -n 2> /dev/null | awk '
    / ARP, / { next }
    / IP 10\.231\.0\.[12]\.[0-9]+ > 10\.231\.0\.[12]\.[0-9]+: UDP/ { udp++; next }
    # Later fragments of a large datagram (tcpdump shows no ports for them).
    / IP 10\.231\.0\.[12] > 10\.231\.0\.[12]: ip-proto-17/ { fragments++; next }
    # Port unreachable: the initial peers are probed on ports no participant holds.
    / IP 10\.231\.0\.[12] > 10\.231\.0\.[12]: ICMP .* unreachable/ { icmp++; next }
    { bad++; if (bad < 5) print "unexpected: " $0 }
    END { print udp " UDP, " fragments + 0 " fragments and " icmp + 0 " ICMP port-unreachable packets, all between 10.231.0.1 and 10.231.0.2"
          exit bad > 0 || udp == 0 }'
}
only_the_pair "$scratch/veth_encrypt.pcap" || fail "ENCRYPT: traffic other than the pair's unicast"
found=$(samples_in_clear "$scratch/veth_encrypt.pcap" "$scratch/collected_encrypt.csv")
echo "ENCRYPT: $found of 60 known RigState samples found in clear in $(stat -c %s "$scratch/veth_encrypt.pcap") bytes of capture"
[ "$found" = 0 ] || fail "ENCRYPT: RigState payloads in clear on the veth"

echo "== SIGN (control: payloads signed, not encrypted)"
run sign
only_the_pair "$scratch/veth_sign.pcap" || fail "SIGN: traffic other than the pair's unicast"
found=$(samples_in_clear "$scratch/veth_sign.pcap" "$scratch/collected_sign.csv")
echo "SIGN: $found of 60 known RigState samples found in clear"
[ "$found" -ge 50 ] || fail "SIGN: the search found only $found samples in clear: it cannot tell ENCRYPT from SIGN"
echo "PASS"
