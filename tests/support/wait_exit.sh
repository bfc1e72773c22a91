# wait_exit PID SECONDS: bounded wait for a process this test started to end
# (0 when it has, 1 when it still runs after SECONDS). Sourced by the tests'
# common.sh files.
wait_exit() {
  local pid="$1" limit="$2"
  for _ in $(seq 1 $((limit * 10))); do
    kill -0 "$pid" 2>/dev/null || return 0
    sleep 0.1
  done
  return 1
}
