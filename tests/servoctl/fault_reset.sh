# servoctl through a FAULT: a controller that commands 500 A trips the
# supervisor once switched to; disarm and arm are refused in FAULT, the drive
# is disabled, and `servoctl reset` brings the supervisor back to IDLE once
# the overspeed has cleared.
source "$(dirname "$0")/common.sh"
system="$configs/system_fault.yaml"

start_system pid
step arm
step start
step switch dsftsc_feso

# Bounded: the trip comes within about 0.2 s of overspeed.
state=
for _ in $(seq 1 40); do
  all_alive
  ctl status > "$scratch/status" || fail "status failed"
  state=$(field "$scratch/status" state)
  [ "$state" = FAULT ] && break
  sleep 0.25
done
cat "$scratch/status"
[ "$state" = FAULT ] || fail "no FAULT after switching to the 500 A controller (state $state)"
field "$scratch/status" 'fault reason' | grep -q overspeed || fail "fault reason: $(field "$scratch/status" 'fault reason')"
[ "$(field "$scratch/status" trips)" = 1 ] || fail "trips: $(field "$scratch/status" trips)"

set +e
ctl disarm > /dev/null 2> "$scratch/err"; code_disarm=$?
ctl arm > /dev/null 2>> "$scratch/err"; code_arm=$?
set -e
cat "$scratch/err"
[ "$code_disarm" = 1 ] && grep -Eq "disarm refused: the supervisor is in FAULT \((hard )?overspeed" "$scratch/err" ||
  fail "disarm in FAULT: exit $code_disarm"
[ "$code_arm" = 1 ] && grep -q "arm refused: the supervisor is in FAULT" "$scratch/err" ||
  fail "arm in FAULT: exit $code_arm"
ctl --timeout 10 echo servo/rig/command --count 1 > "$scratch/command"
cat "$scratch/command"
grep -q "enable=false mode=DRIVE_DISABLED" "$scratch/command" || fail "the drive is not disabled in FAULT"

# The supervisor refuses the reset while the motor is still over speed; an
# operator retries. Bounded: 10 tries.
ok=0
for _ in $(seq 1 10); do
  all_alive
  if ctl reset > "$scratch/out" 2> "$scratch/err"; then ok=1; break; fi
  cat "$scratch/err"
done
[ $ok = 1 ] || fail "reset never confirmed"
head -n 1 "$scratch/out"
grep -q "^reset: IDLE at cycle" "$scratch/out" || fail "reset: $(head -n 1 "$scratch/out")"
ctl status > "$scratch/status"
cat "$scratch/status"
[ "$(field "$scratch/status" state)" = IDLE ] || fail "not IDLE after reset"
[ "$(field "$scratch/status" 'fault reason')" = - ] || fail "fault reason left after reset"
all_alive
echo "PASS"
