# SIGTERM to servo-node while the motor turns (lockstep and real time, an
# hour-long sine, dsftsc_feso driving): the supervisor stops the motor under
# control before the node exits (STOPPING, then IDLE at standstill, within
# StopOnExit's bound), and the node exits 0. Not a coast: the log shows the
# stop's start speed and its end at standstill.
source "$(dirname "$0")/common.sh"
for system in sim_node_lockstep sim_node_realtime; do
  log="$scratch/$system.log"
  "$SERVO_BIN/servo-node" --system "config/system/$system.yaml" \
    --experiment tests/node/configs/sine_hour.yaml --id dsftsc_feso > "$log" 2>&1 &
  pid=$!
  started+=($pid)
  # Into the run: the sine turns the motor from its first second on.
  for _ in $(seq 1 300); do
    grep -q "cycles of" "$log" && break
    sleep 0.1
  done
  sleep 3
  kill -TERM "$pid"
  wait_exit "$pid" 20 || fail "$system: servo-node still runs 20 s after SIGTERM"
  set +e
  wait "$pid"
  code=$?
  set -e
  unset 'started[-1]'
  [ "$code" = 0 ] || fail "$system: exit $code"
  grep -E "controlled stop at cycle [0-9]+: STOPPING from" "$log" ||
    fail "$system: no controlled stop logged"
  line=$(grep -E "stopped on request: [0-9]+ cycles to the drive disabled \(bound [0-9]+\), IDLE" "$log") ||
    fail "$system: the node did not end its stop in IDLE"
  echo "$system: $line"
  grep -q "drive disabled at standstill" "$log" || fail "$system: the stop did not end at standstill"
done
echo PASS
