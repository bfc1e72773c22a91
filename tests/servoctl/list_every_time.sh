# `servoctl list`, as an operator runs it (default waits), 20 times against a
# lockstep system with every service up: every service is seen every time.
source "$(dirname "$0")/common.sh"

start_system dsftsc_feso
runs=20 misses=0
give_up=$((SECONDS + 65))
for i in $(seq 1 $runs); do
  [ $SECONDS -lt $give_up ] || fail "20 lists took over 65 s (run $i)"
  all_alive
  t0=$EPOCHREALTIME
  timeout 30 "$SERVO_BIN/servoctl" --system "$system" list > "$scratch/list$i" 2> "$scratch/list$i.err" ||
    fail "servoctl list (run $i) exited $?: $(cat "$scratch/list$i.err")"
  took=$(awk -v a="$t0" -v b="$EPOCHREALTIME" 'BEGIN { printf "%.2f", b - a }')
  seen=1
  for s in rig observer supervisor controller/dsftsc_feso controller/pid; do
    grep -Eq "^$s +[0-9]+ " "$scratch/list$i" || seen=0
  done
  if [ $seen = 0 ] || grep -q "not answering" "$scratch/list$i"; then
    misses=$((misses + 1))
    echo "run $i (${took} s): a service is missing" >&2
    cat "$scratch/list$i" "$scratch/list$i.err" >&2
  else
    echo "run $i: every service seen (${took} s)"
  fi
done
[ $misses = 0 ] || fail "$misses of $runs lists missed a running service"
echo "PASS: $runs of $runs lists saw every service"
