# A drive file that names its drive's EDS (`eds:`): the bridge starts the
# drive the EDS describes, and refuses another one by name before it writes
# anything. The EDS is the simulated drive's own (servo-can-drive-sim
# --write-eds); the second run's copy names another product code.
source "$(dirname "$0")/common.sh"
can_system lockstep "simulated_drive: {inject: []}"
"$SERVO_BIN/servo-can-drive-sim" --drive config/drives/sim_drive.yaml \
  --write-eds "$scratch/drive.eds" > "$scratch/write_eds.log" 2>&1 || fail "--write-eds"
{ cat config/drives/sim_drive.yaml; echo "eds: drive.eds"; } > "$scratch/drive.yaml"
sed -i "s#^drive: .*#drive: $scratch/drive.yaml#" "$scratch/bridge.yaml"

# The drive the EDS describes: configured and started, then SIGTERM.
"$SERVO_BIN/servo-can-bridge" --system "$scratch/system.yaml" \
  --experiment "$configs/sine_short.yaml" > "$scratch/match.log" 2>&1 &
pid=$!
started+=($pid)
for _ in $(seq 1 300); do
  grep -q "configured and started" "$scratch/match.log" && break
  kill -0 "$pid" 2>/dev/null || break
  sleep 0.1
done
grep -q "as its EDS $scratch/drive.eds describes it" "$scratch/match.log" ||
  fail "the bridge did not take the drive file's EDS"
grep -q "configured and started" "$scratch/match.log" || { cat "$scratch/match.log"; fail "the matching drive did not start"; }
kill -TERM "$pid"
wait_exit "$pid" 20 || fail "the bridge still runs 20 s after SIGTERM"

# Another product: refused, naming both identities, before any run.
sed -i -E "s#^ProductNumber=.*#ProductNumber=0x00ABCDEF#I" "$scratch/drive.eds"
sed -i -E '/^\[1018sub2\]/,/^\[/ s#^DefaultValue=.*#DefaultValue=0x00ABCDEF#I' "$scratch/drive.eds"
set +e
timeout 60 "$SERVO_BIN/servo-can-bridge" --system "$scratch/system.yaml" \
  --experiment "$configs/sine_short.yaml" > "$scratch/mismatch.log" 2>&1
status=$?
set -e
cat "$scratch/mismatch.log"
[ "$status" -ne 0 ] && [ "$status" -ne 124 ] || fail "exit status $status"
grep -q "the drive file's EDS says" "$scratch/mismatch.log" || fail "the mismatch is not named"
grep -qi "product 0x00ABCDEF" "$scratch/mismatch.log" || fail "the EDS's product is not named"
! grep -q "configured and started" "$scratch/mismatch.log" || fail "the bridge went on"
echo "PASS"
