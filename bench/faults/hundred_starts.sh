#!/usr/bin/env bash
# Start-up reliability: runs a short real-time experiment N times in a row
# (100 by default) through servo-launch and counts the runs that finish
# (cleanly, or with a supervisor FAULT), fail and deadlock. A run deadlocks
# when it is still going after its bound (3x the experiment plus a start-up
# allowance) and its rig has not stepped its last cycle, or when the rig
# reports it got no DriveCommand for cycle 0 (the rig gives up on its own
# after 4x lockstep_timeout: the cycle-0 deadlock, turned into an error). Over
# the bound with every cycle stepped is "slow".
#   bash bench/faults/hundred_starts.sh [--runs N] [--system FILE] [--experiment FILE]
#        [--build DIR] [--keep DIR]
# Every run is niced (nice -n 10); a run over its bound is ended by PID:
# SIGTERM to servo-launch, then SIGKILL to it and its children.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
runs=100
system=config/system/sim_realtime.yaml
experiment=bench/faults/configs/sine_1s.yaml
build=$root/build
keep=
while [ $# -gt 0 ]; do
  case $1 in
    --runs) runs=$2; shift 2 ;;
    --system) system=$2; shift 2 ;;
    --experiment) experiment=$2; shift 2 ;;
    --build) build=$2; shift 2 ;;
    --keep) keep=$2; shift 2 ;;
    *) sed -n "2,13p" "$0" >&2; exit 2 ;;
  esac
done
bin=$build/bin
[ -x "$bin/servo-launch" ] || { echo "no $bin/servo-launch: build first" >&2; exit 2; }
cd "$root"
export SERVO_DDS_DOMAIN=${SERVO_DDS_DOMAIN:-232}
duration=$(sed -n 's/^duration_s: *//p' "$experiment")
[ -n "$duration" ] || { echo "$experiment: no duration_s" >&2; exit 2; }
# servo-launch's start-up (discovery, every service ready) takes a few
# seconds; 3x (experiment + 5 s) stays under the rig's own 20 s cycle-0 limit
# only for short experiments, so the cycle-0 message is checked too.
bound=$(python3 -c "print(int(3 * ($duration + 5)))")
period=$(sed -n 's/^base_period_s: *//p' "$experiment")
cycles=$(python3 -c "print(round($duration / $period))")
out=$(mktemp -d /tmp/servo-starts.XXXXXX)
pid=
trap 'rm -rf "$out"' EXIT
# Stopped by hand: end the run in progress too.
trap '[ -z "$pid" ] || end_run "$pid"; exit 130' INT TERM
results=$out/results.tsv
: > "$results"
touch "$out/mark"

# Ends servo-launch $1 and, if it leaves any, its children: by PID only.
end_run() {
  local pid=$1 kids
  kids=$(ps -o pid= --ppid "$pid" 2>/dev/null || true)
  kill -TERM "$pid" 2>/dev/null || true
  for _ in $(seq 1 100); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
  kill -KILL "$pid" 2>/dev/null || true
  for k in $kids; do kill -KILL "$k" 2>/dev/null || true; done
}

echo "$runs starts of $system with $experiment (domain $SERVO_DDS_DOMAIN, bound $bound s a run)" >&2
for i in $(seq 1 "$runs"); do
  log=$out/run$i.log
  start=$(date +%s.%N)
  nice -n 10 "$bin/servo-launch" --system "$system" --experiment "$experiment" \
    --out "$out/run$i" > "$log" 2>&1 &
  pid=$!
  status=
  while kill -0 "$pid" 2>/dev/null; do
    if python3 -c "import sys; sys.exit(0 if $(date +%s.%N) - $start > $bound else 1)"; then
      # Over the bound: a deadlock if the rig has not stepped its last cycle,
      # else a run slowed (e.g. by the machine's load) after its cycles.
      if grep -q ": finished at cycle $cycles\b" "$log"; then
        status=slow
      else
        status=deadlocked
      fi
      end_run "$pid"
      break
    fi
    sleep 0.2
  done
  rc=0
  wait "$pid" 2>/dev/null || rc=$?
  wall=$(python3 -c "print(f'{$(date +%s.%N) - $start:.2f}')")
  if [ -z "$status" ]; then
    if grep -q "no DriveCommand for cycle 0" "$log"; then
      status=deadlocked
    elif [ "$rc" = 0 ] && grep -q "FAULT at cycle" "$log"; then
      status=faulted  # finished, but the supervisor tripped
    elif [ "$rc" = 0 ]; then
      status=finished
    else
      status=failed
    fi
  fi
  why=$(grep -m1 -E "FAULT at cycle|error|no DriveCommand|not ready|not matched" "$log" |
    sed 's/^\[[^]]*\] \[[a-z]*\] //' | cut -c1-150 || true)
  # The rig's count of commands that came after their cycle's deadline, and
  # the supervisor's first switch (none is scripted: any is a watchdog's).
  late=$(sed -n 's/.*: \([0-9]*\) late commands, .*/\1/p' "$log" | tail -1)
  switch=$(grep -m1 -o "switch at cycle .*" "$log" | cut -c1-100 || true)
  printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$i" "$status" "$rc" "$wall" "${late:--}" "$why" \
    "$switch" >> "$results"
  printf 'run %d: %s (exit %s, %s s)%s\n' "$i" "$status" "$rc" "$wall" "${why:+: $why}" >&2
  if [ "$status" != finished ] && [ -n "$keep" ]; then
    mkdir -p "$keep"
    cp "$log" "$keep/run$i.log"
  fi
  rm -rf "$out/run$i"
done

python3 "$root/bench/faults/starts_table.py" "$results" "$system" "$experiment" || true
# Every run ended cleanly or was ended: what did they leave in /dev/shm?
sleep 2
bash "$root/tests/shm/no_leftover_segments.sh" --since "$out/mark" --domain "$SERVO_DDS_DOMAIN" || true
