# Shared by the recorder tests: where things are, a scratch dir, and the Node checks.
set -euo pipefail
: "${SERVO_BIN:?}" "${SERVO_SOURCE:?}" "${SERVO_DDS_DOMAIN:?}"
cd "$SERVO_SOURCE"
scratch=$(mktemp -d /tmp/servo-recorder-test.XXXXXX)
trap 'rm -rf "$scratch"' EXIT
configs="$SERVO_SOURCE/tests/recorder/configs"
checks="$SERVO_SOURCE/tests/mcap_node"

fail() { echo "FAIL: $*" >&2; exit 1; }

check_trace() { node "$checks/check_trace.mjs" "$@"; }
check_stream() { node "$checks/check_stream.mjs" "$@"; }

source "$SERVO_SOURCE/tests/support/wait_exit.sh"
