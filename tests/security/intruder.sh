# An intruder without an identity (a plain Fast DDS participant, and a Cyclone
# DDS program built from the IDL alone) publishes OperatorCommand ARM/START and
# a 500 A DriveCommand. Without security (control) both reach the supervisor's
# and the rig's readers; with security nothing of theirs is matched: the
# system stays IDLE, the rig applies no current, the supervisor logs no
# operator command. A monitor identity reads supervisor status and rig state,
# and its OperatorCommand writer is refused. The operator (servoctl) can arm.
source "$(dirname "$0")/common.sh"
: "${SECURITY_PROBE:?}"
[ -n "${CYCLONE_INTRUDER:-}" ] && [ -x "$CYCLONE_INTRUDER" ] ||
  fail "the Cyclone DDS intruder was not built (install cyclonedds-dev: deploy/install-deps.sh)"
experiment=tests/servoctl/configs/sine_long.yaml
plain=tests/servoctl/configs/system.yaml
system="$scratch/system.yaml"
credentials "$scratch/cred"
secure_system "$plain" "$system" "$scratch/cred" encrypt

# start NAME SYSTEM PROGRAM ARGS...
start() {
  local name=$1 sys=$2 program=$3
  shift 3
  start_logged "$name" "$SERVO_BIN/$program" --system "$sys" --experiment "$experiment" "$@"
}
intrude() {  # TAG: both intruders at once, 3 s each
  timeout 60 "$SECURITY_PROBE" intruder 3 > "$scratch/fastdds_$1.out" 2> "$scratch/fastdds_$1.log" &
  local fast=$!
  timeout 60 "$CYCLONE_INTRUDER" "$SERVO_DDS_DOMAIN" 3 > "$scratch/cyclone_$1.out" 2> "$scratch/cyclone_$1.log" ||
    fail "cyclone intruder failed: $(cat "$scratch/cyclone_$1.log")"
  wait $fast || fail "Fast DDS intruder failed: $(cat "$scratch/fastdds_$1.log")"
  cat "$scratch/fastdds_$1.out" "$scratch/cyclone_$1.out"
}

echo "== control: security off, the supervisor and the rig waiting for their peers"
start control_supervisor "$plain" servo-supervisor --id dsftsc_feso
start control_rig "$plain" servo-rig-sim
sleep 2
intrude control
for key in fastdds_control:intruder_operator_command_readers fastdds_control:intruder_drive_command_readers \
  cyclone_control:cyclone_operator_command_readers cyclone_control:cyclone_drive_command_readers; do
  [ "$(value "$scratch/${key%%:*}.out" "${key#*:}")" -ge 1 ] ||
    fail "control: ${key#*:} is 0: without security the intruder should reach the services (test would prove nothing)"
done
grep -q "servo-supervisor: operator" "$scratch/control_supervisor.log" && echo "control: the supervisor logged the intruder's commands"
stop_started

echo "== security on (ENCRYPT): the whole system, supervisor waiting for the operator"
ctl() { timeout 60 "$SERVO_BIN/servoctl" --system "$system" --discovery-timeout 15 "$@"; }
start supervisor "$system" servo-supervisor --id dsftsc_feso
start observer "$system" servo-observer
start controller_dsftsc_feso "$system" servo-controller --id dsftsc_feso
start controller_pid "$system" servo-controller --id pid
start rig "$system" servo-rig-sim
ready=0
for _ in $(seq 1 60); do
  ctl list > "$scratch/list" 2> /dev/null || true
  ready=1
  for s in rig observer supervisor controller/dsftsc_feso controller/pid; do
    grep -Eq "^$s +[0-9]+ +yes " "$scratch/list" || ready=0
  done
  awk '$1 == "rig" && $4 > 0 { found = 1 } END { exit !found }' "$scratch/list" || ready=0
  # The supervisor past cycle 0 too: in lockstep it waits for the estimate of
  # k - 1, so it steps on only once every secure reader matched (under
  # ENCRYPT the handshakes took longer than servoctl's status wait once).
  awk '$1 == "supervisor" && $4 > 0 { found = 1 } END { exit !found }' "$scratch/list" || ready=0
  [ $ready = 1 ] && break
  sleep 1
done
cat "$scratch/list"
[ $ready = 1 ] || fail "the secure system never became ready"

intrude secure
for key in fastdds_secure:intruder_operator_command_readers fastdds_secure:intruder_drive_command_readers \
  fastdds_secure:intruder_rig_state_writers fastdds_secure:intruder_rig_states_received \
  cyclone_secure:cyclone_operator_command_readers cyclone_secure:cyclone_drive_command_readers \
  cyclone_secure:cyclone_rig_state_writers cyclone_secure:cyclone_rig_states_received; do
  got=$(value "$scratch/${key%%:*}.out" "${key#*:}")
  [ "$got" = 0 ] || fail "security on: ${key#*:} = $got"
done
[ "$(value "$scratch/fastdds_secure.out" intruder_rounds)" -ge 10 ] || fail "the Fast DDS intruder barely ran"
[ "$(value "$scratch/cyclone_secure.out" cyclone_rounds)" -ge 10 ] || fail "the Cyclone intruder barely ran"

ctl --timeout 20 status > "$scratch/status" || fail "servoctl status (operator identity) failed"
cat "$scratch/status"
grep -Eq "^  state +IDLE$" "$scratch/status" || fail "the system left IDLE"
grep -q "servo-supervisor: operator" "$scratch/supervisor.log" && fail "the supervisor received an operator command"
ctl echo servo/rig/state --count 50 > "$scratch/states" || fail "echo rig state"
python3 - "$scratch/states" <<'PY'
import sys
currents = [float(f.split("=")[1]) for line in open(sys.argv[1]) for f in line.split() if f.startswith("measured_current=")]
rejected = [int(f.split("=")[1]) for line in open(sys.argv[1]) for f in line.split() if f.startswith("rejected_commands=")]
assert len(currents) == 50, len(currents)
assert max(abs(c) for c in currents) == 0.0, f"the rig applied current: max {max(abs(c) for c in currents)} A"
assert max(rejected) == 0, f"the rig counted {max(rejected)} rejected commands"
print(f"rig: {len(currents)} states after the intrusion, measured current 0 A, 0 rejected commands")
PY

echo "== the monitor identity"
timeout 60 "$SECURITY_PROBE" monitor "$system" 20 > "$scratch/monitor.out" 2> "$scratch/monitor.log" ||
  fail "monitor probe failed: $(cat "$scratch/monitor.log")"
cat "$scratch/monitor.out"
[ "$(value "$scratch/monitor.out" monitor_supervisor_status_received)" -ge 1 ] || fail "monitor read no supervisor status"
[ "$(value "$scratch/monitor.out" monitor_rig_state_received)" -ge 1 ] || fail "monitor read no rig state"
value "$scratch/monitor.out" monitor_operator_writer | grep -q "^refused" || fail "the monitor's OperatorCommand writer was not refused"

echo "== the operator identity arms"
ctl arm > "$scratch/arm" 2>&1 || fail "servoctl arm: $(cat "$scratch/arm")"
head -n 1 "$scratch/arm"
grep -q "^arm: ARMED at cycle" "$scratch/arm" || fail "arm not confirmed"
echo "PASS"
