# servo-can end to end: the simulated drive's own EDS checked and turned into
# a drive file that loads; then against servo-can-drive-sim on a virtual bus:
# scan finds node 1, info prints its identity and shows an object it lacks
# (0x6084, made to abort) with the abort, an SDO write reads back, an abort
# is named, NMT changes the state its heartbeat shows, dump decodes.
# Bounded: every command has a timeout; the drive is ended by its PID.
source "$(dirname "$0")/common.sh"
tool="$SERVO_BIN/servo-can"
sim="$SERVO_BIN/servo-can-drive-sim"
drive="$SERVO_SOURCE/config/drives/sim_drive.yaml"
bus="cantool-$$"
expect_exit() {  # expect_exit CODE OUTFILE COMMAND...: runs it, fails unless it exits CODE
  local code=$1 out=$2
  shift 2
  set +e
  timeout 20 "$@" > "$out" 2>&1
  local got=$?
  set -e
  cat "$out"
  [ "$got" -eq "$code" ] || fail "exit $got, not $code: $*"
}

# Before the bus: the EDS.
"$sim" --drive "$drive" --write-eds "$scratch/sim.eds"
expect_exit 0 "$scratch/check" "$tool" eds check "$scratch/sim.eds"
grep -q "result: usable by the bridge" "$scratch/check" || fail "sim EDS not usable"
grep -q "modes:    0x00000300 CSV, CST" "$scratch/check" || fail "no modes line"
expect_exit 0 "$scratch/df" "$tool" eds drive-file "$scratch/sim.eds" --node-id 1 -o "$scratch/drive.yaml"
grep -q "(loads as a drive file)" "$scratch/df" || fail "drive file not loaded back"
grep -q "^eds: sim.eds$" "$scratch/drive.yaml" || fail "eds: not relative to the drive file"
expect_exit 1 "$scratch/io" "$tool" eds check "$SERVO_SOURCE/tests/can/fixtures/io_module.eds"
grep -q "profile 401, not CiA 402" "$scratch/io" || fail "I/O module not named as such"
printf '[1000]\nParameterName=Device type\nDataType=0x0007\nDefaultValue=0x2O192\n' > "$scratch/bad.eds"
expect_exit 2 "$scratch/bad" "$tool" eds check "$scratch/bad.eds"
grep -q "bad.eds:4: \[1000\] DefaultValue: '0x2O192' is not a number" "$scratch/bad" || fail "no file:line"
expect_exit 2 "$scratch/cl" "$tool" sdo read 1 6041 --type u64 --bus "vbus:$bus"

# On the bus.
"$sim" --bus "vbus:$bus@1000000" --drive "$drive" \
  --experiment "$SERVO_SOURCE/config/experiments/sine.yaml" --idle-exit-s 30 \
  --inject sdo-abort@0x6084:0x06020000 \
  --remove-bus-at-exit > "$scratch/sim.log" 2>&1 &
sim_pid=$!
started+=("$sim_pid")
sleep 0.5
"$tool" dump --bus "vbus:$bus" --seconds 8 > "$scratch/dump" 2>&1 &
dump_pid=$!
sleep 0.2
start_ns=$(date +%s%N)
expect_exit 0 "$scratch/scan" "$tool" scan --bus "vbus:$bus"
scan_ms=$(( ($(date +%s%N) - start_ns) / 1000000 ))
grep -q "^node 1: device type 0x00020192 (CiA 402)" "$scratch/scan" || fail "scan did not find node 1"
echo "scan took $scan_ms ms"
expect_exit 0 "$scratch/info" "$tool" info 1 --bus "vbus:$bus"
grep -q '0x1008:0 device name *"servo-can-drive-sim"' "$scratch/info" || fail "no device name"
grep -q "0x1018:2 product code *1026 (0x00000402)" "$scratch/info" || fail "no identity"
grep -q "0x6084:0 profile deceleration *not available: SDO abort 0x06020000" "$scratch/info" \
  || fail "missing object not shown with its abort"
expect_exit 0 "$scratch/w" "$tool" sdo write 1 0x6072 1234 --type u16 --bus "vbus:$bus"
expect_exit 0 "$scratch/r" "$tool" sdo read 1 6072 --type u16 --bus "vbus:$bus"
grep -q "node 1 0x6072:0 = 1234 (0x04D2)" "$scratch/r" || fail "write did not read back"
expect_exit 1 "$scratch/abort" "$tool" sdo read 1 0x1018:9 --bus "vbus:$bus"
grep -q "aborted: 0x06090011 (sub-index does not exist)" "$scratch/abort" || fail "abort not named"
expect_exit 0 "$scratch/hb" "$tool" sdo write 1 1017 20 --type u16 --bus "vbus:$bus"
expect_exit 0 "$scratch/start" "$tool" nmt 1 start --bus "vbus:$bus"
grep -q "heartbeat after .* s: operational" "$scratch/start" || fail "no operational heartbeat"
expect_exit 0 "$scratch/stop" "$tool" nmt 1 stop --bus "vbus:$bus"
grep -q ": stopped" "$scratch/stop" || fail "no stopped heartbeat"
expect_exit 0 "$scratch/reset" "$tool" nmt 1 reset --bus "vbus:$bus"
grep -q "node 1 sent its boot-up" "$scratch/reset" || fail "no boot-up after reset"
wait $dump_pid
grep -q "NMT start remote node: node 1" "$scratch/dump" || fail "dump: no NMT"
grep -q "SDO request node 1: download 0x6072:0 = 0x04D2 (2 bytes)" "$scratch/dump" || fail "dump: no SDO"
grep -q "SDO response node 1: abort 0x1018:9: 0x06090011" "$scratch/dump" || fail "dump: no abort"
grep -q "heartbeat node 1: stopped" "$scratch/dump" || fail "dump: no heartbeat"
grep -q "boot-up node 1" "$scratch/dump" || fail "dump: no boot-up"
echo "dump: $(wc -l < "$scratch/dump") frames decoded"
echo PASS
