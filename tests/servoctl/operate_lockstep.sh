# servoctl against a lockstep system started by hand (rig, observer, the
# supervisor in `start: operator`, dsftsc_feso and pid): list, status, arm,
# start, switch, echo, watch, disarm, with the refusals in between.
source "$(dirname "$0")/common.sh"

start_system dsftsc_feso
grep -q "not answering" "$scratch/list" && fail "list reports a missing service"

ctl status > "$scratch/status" || fail "status failed"
cat "$scratch/status"
[ "$(field "$scratch/status" state)" = IDLE ] || fail "not IDLE under start: operator"
[ "$(field "$scratch/status" 'active controller')" = dsftsc_feso ] || fail "active controller"

# Refused in IDLE: start needs ARMED, reset needs FAULT. Nothing is sent.
set +e
ctl start > "$scratch/out" 2> "$scratch/err"; code_start=$?
ctl reset > "$scratch/out_reset" 2>&1; code_reset=$?
set -e
[ "$code_start" = 1 ] && grep -q "arm it first" "$scratch/err" ||
  fail "start in IDLE: exit $code_start: $(cat "$scratch/out" "$scratch/err")"
[ "$code_reset" = 0 ] && grep -q "no fault to reset" "$scratch/out_reset" ||
  fail "reset in IDLE (no fault) should succeed without sending, exit $code_reset: $(cat "$scratch/out_reset")"

step arm
grep -q "^arm: ARMED at cycle" "$scratch/out" || fail "arm not confirmed"
[ "$(field "$scratch/out" state)" = ARMED ] || fail "arm: status not ARMED"
ctl status > "$scratch/status"
[ "$(field "$scratch/status" state)" = ARMED ] || fail "status after arm: $(field "$scratch/status" state)"
step arm  # again: already done, success, nothing sent
grep -q "already ARMED" "$scratch/out" || fail "a second arm should report 'already ARMED'"

step start
grep -q "^start: RUNNING at cycle" "$scratch/out" || fail "start not confirmed"
set +e
ctl arm > /dev/null 2> "$scratch/err"; code_arm=$?
set -e
[ "$code_arm" = 1 ] && grep -q "arm is accepted in IDLE only" "$scratch/err" ||
  fail "arm while RUNNING: exit $code_arm: $(cat "$scratch/err")"

step switch pid
grep -q "^switch: controller pid active at cycle" "$scratch/out" || fail "switch not confirmed"
[ "$(field "$scratch/out" 'active controller')" = pid ] || fail "switch: status names another controller"
[ "$(field "$scratch/out" state)" = RUNNING ] || fail "switch: not RUNNING"
ctl status > "$scratch/status"
cat "$scratch/status"
[ "$(field "$scratch/status" 'active controller')" = pid ] || fail "status after switch"
[ "$(field "$scratch/status" switches)" -ge 1 ] || fail "no switch counted"

ctl echo servo/rig/state --count 3 > "$scratch/echo"
cat "$scratch/echo"
[ "$(wc -l < "$scratch/echo")" = 3 ] || fail "echo --count 3 printed $(wc -l < "$scratch/echo") lines"
[ "$(grep -Ec '^cycle=[0-9]+ time_s=[^ ]+ motor_position=[^ ]+ .* command_latency_us=[^ ]+$' "$scratch/echo")" = 3 ] ||
  fail "echo lines are not field=value RigState lines"
ctl --timeout 10 echo servo/controller/pid/output --count 2 > "$scratch/echo_pid"
grep -c "controller_id=pid .* valid=true" "$scratch/echo_pid" | grep -qx 2 || fail "controller output echo"
ctl --timeout 10 echo servo/supervisor/status --count 1 | grep -q "state=SUPERVISOR_RUNNING active_controller=pid" ||
  fail "status echo"

# --watch: a block every 0.5 s until SIGINT, then exit 0. Interrupted once
# two blocks are out (bounded: 30 s).
"$SERVO_BIN/servoctl" --system "$system" status --watch > "$scratch/watch" 2>&1 &
watch_pid=$!
started+=($watch_pid)
for _ in $(seq 1 300); do
  [ "$(grep -c '^supervisor status at cycle' "$scratch/watch")" -ge 2 ] && break
  sleep 0.1
done
kill -INT "$watch_pid"
for _ in $(seq 1 50); do kill -0 "$watch_pid" 2>/dev/null || break; sleep 0.1; done
set +e
wait "$watch_pid"
code_watch=$?
set -e
unset 'started[-1]'
[ "$code_watch" = 0 ] || fail "status --watch ended by SIGINT: exit $code_watch"
[ "$(grep -c '^supervisor status at cycle' "$scratch/watch")" -ge 2 ] || { cat "$scratch/watch"; fail "--watch printed fewer than 2 blocks in 30 s"; }
echo "--watch: $(grep -c '^supervisor status at cycle' "$scratch/watch") blocks before SIGINT"

step disarm
grep -q "^disarm: IDLE at cycle" "$scratch/out" || fail "disarm not confirmed"
ctl status > "$scratch/status"
cat "$scratch/status"
[ "$(field "$scratch/status" state)" = IDLE ] || fail "status after disarm"
all_alive
echo "PASS"
