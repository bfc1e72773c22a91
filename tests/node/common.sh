# Shared by the node tests: where things are, a scratch dir, the processes
# this test started (and only those, by PID), ended on exit.
set -euo pipefail
: "${SERVO_BIN:?}" "${SERVO_SOURCE:?}" "${SERVO_DDS_DOMAIN:?}"
cd "$SERVO_SOURCE"
configs="$SERVO_SOURCE/tests/node/configs"
checks="$SERVO_SOURCE/tests/mcap_node"
scratch=$(mktemp -d /tmp/servo-node-test.XXXXXX)
started=()
cleanup() {
  local p
  for p in "${started[@]}"; do kill -TERM "$p" 2>/dev/null || true; done
  for _ in $(seq 1 50); do
    local alive=0
    for p in "${started[@]}"; do kill -0 "$p" 2>/dev/null && alive=1; done
    [ $alive = 0 ] && break
    sleep 0.1
  done
  for p in "${started[@]}"; do kill -KILL "$p" 2>/dev/null || true; done
  rm -rf "$scratch"
}
trap cleanup EXIT
fail() {
  echo "FAIL: $*" >&2
  for f in "$scratch"/*.log; do [ -e "$f" ] && { echo "--- $f"; tail -n 20 "$f"; }; done >&2
  exit 1
}
check_trace() { node "$checks/check_trace.mjs" "$@"; }
check_stream() { node "$checks/check_stream.mjs" "$@"; }
source "$SERVO_SOURCE/tests/support/wait_exit.sh"
