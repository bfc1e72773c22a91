# Shared by servoctl's tests: the tests' library, the DDS domain, the system
# they start, and servoctl against it.
source "$(dirname "${BASH_SOURCE[0]}")/../support/common.sh"
: "${SERVO_DDS_DOMAIN:?}"
configs="$SERVO_SOURCE/tests/servoctl/configs"
system="$configs/system.yaml"
experiment="$configs/sine_long.yaml"

# servoctl ARGS...: bounded, against the test's system file. Discovery gets
# more time than servoctl's default 5 s: ctest may run other DDS tests beside.
ctl() { timeout 60 "$SERVO_BIN/servoctl" --system "$system" --discovery-timeout 15 "$@"; }

# start NAME PROGRAM ARGS...: a service of the system in the background.
start() {
  local name=$1 program=$2
  shift 2
  start_logged "$name" "$SERVO_BIN/$program" --system "$system" --experiment "$experiment" "$@"
  echo "started $program $* (pid $!)"
}

# start_system SUPERVISOR_ID: the rig, observer, supervisor and both
# controllers, then a bounded wait until `servoctl list` shows every one ready
# and the rig stepping.
start_system() {
  local s ready=0 give_up=$((SECONDS + 60))
  start supervisor servo-supervisor --id "$1"
  start observer servo-observer
  start controller_dsftsc_feso servo-controller --id dsftsc_feso
  start controller_pid servo-controller --id pid
  start rig servo-rig-sim
  while [ $SECONDS -lt $give_up ]; do
    all_alive
    ctl list > "$scratch/list" 2> "$scratch/list.err" || true
    ready=1
    for s in rig observer supervisor controller/dsftsc_feso controller/pid; do
      grep -Eq "^$s +[0-9]+ +yes " "$scratch/list" || ready=0
    done
    awk '$1 == "rig" && $4 > 0 { found = 1 } END { exit !found }' "$scratch/list" || ready=0
    [ $ready = 1 ] && break
    sleep 0.5
  done
  cat "$scratch/list"
  [ $ready = 1 ] || fail "servoctl list never showed every service ready and the rig stepping: $(cat "$scratch/list.err")"
}

# field FILE NAME: a row of a status block (`servoctl status`, and what
# arm, start, ... print after their first line).
field() { sed -n "s/^  $2  *//p" "$1"; }

# step COMMAND...: servoctl COMMAND must succeed; its result is in
# $scratch/out, its first line is shown.
step() {
  ctl "$@" > "$scratch/out" 2> "$scratch/err" ||
    fail "servoctl $* failed: $(cat "$scratch/out" "$scratch/err")"
  head -n 1 "$scratch/out"
}

# Every started process still running, or fail naming the one that is not.
all_alive() {
  local p
  for p in "${started[@]}"; do
    kill -0 "$p" 2>/dev/null || fail "process $p ($(ps -o args= -p "$p" 2>/dev/null || echo gone)) exited"
  done
}
