# servo-node that cannot hold /dev/cpu_dma_latency (run as nobody: the
# device is root's 0600 here, as the kernel makes it) on a copy of
# sim_node_realtime.yaml: with the key alone it warns, naming the device,
# the reason and the key, and runs; with cpu_dma_latency_required: true it
# stops before it runs (exit 1), naming the key and the file. Skipped (77)
# where nobody could open it after all, or without root to become nobody.
source "$(dirname "$0")/../support/common.sh"
: "${SERVO_DDS_DOMAIN:?}"
[[ $(id -u) -eq 0 ]] || { echo "SKIP: needs root to run servo-node as nobody"; exit 77; }
[[ -c /dev/cpu_dma_latency ]] || { echo "SKIP: no /dev/cpu_dma_latency"; exit 77; }
as_nobody() { setpriv --reuid=nobody --regid=nogroup --clear-groups "$@"; }
if as_nobody sh -c 'exec 3>/dev/cpu_dma_latency' 2>/dev/null; then
  echo "SKIP: nobody can open /dev/cpu_dma_latency here ($(stat -c '%A %U:%G' /dev/cpu_dma_latency))"
  exit 77
fi
chmod 755 "$scratch"
grep -q '^  cpu_dma_latency_us: 0$' config/system/sim_node_realtime.yaml ||
  fail "sim_node_realtime.yaml does not hold cpu_dma_latency at 0"
sed "s#\.\./#$SERVO_SOURCE/config/#" config/system/sim_node_realtime.yaml >"$scratch/warn.yaml"
sed 's/^  cpu_dma_latency_us: 0$/&\n  cpu_dma_latency_required: true/' "$scratch/warn.yaml" \
  >"$scratch/required.yaml"
sed "s#\.\./#$SERVO_SOURCE/config/#; s/^duration_s: .*/duration_s: 1/" \
  config/experiments/sine.yaml >"$scratch/sine.yaml"
chmod 644 "$scratch"/*.yaml
run_node() { as_nobody timeout 60 "$SERVO_BIN/servo-node" --system "$1" --experiment "$scratch/sine.yaml" --id dsftsc_feso; }

set +e
run_node "$scratch/required.yaml" >"$scratch/required.log" 2>&1
status=$?
set -e
cat "$scratch/required.log"
[[ $status -eq 1 ]] || fail "required and not held: exit $status, not 1"
grep -q "/dev/cpu_dma_latency: cannot open (Permission denied)" "$scratch/required.log" ||
  fail "the error does not name the device and the reason"
grep -q "$scratch/required.yaml: key 'realtime.cpu_dma_latency_required'" "$scratch/required.log" ||
  fail "the error does not name the file and the key"
! grep -q "cycles of" "$scratch/required.log" || fail "it ran its cycles"

set +e
run_node "$scratch/warn.yaml" >"$scratch/warn.log" 2>&1
status=$?
set -e
grep -E "cpu_dma_latency|deadline misses" "$scratch/warn.log"
grep -q "\[warning\] servo-node: /dev/cpu_dma_latency: cannot open (Permission denied)" "$scratch/warn.log" ||
  fail "no warning naming the device and the reason"
grep -q "key 'realtime.cpu_dma_latency_us'" "$scratch/warn.log" || fail "the warning names no key"
grep -q "deadline misses in 1000 cycles" "$scratch/warn.log" || fail "it did not run its cycles (exit $status)"
[[ $status -eq 0 ]] || fail "not held, not required: exit $status"
echo "PASS"
