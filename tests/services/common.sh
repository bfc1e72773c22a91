# Shared by the service tests: where things are, and a bounded scratch dir.
set -euo pipefail
: "${SERVO_BIN:?}" "${SERVO_SOURCE:?}" "${SERVO_DDS_DOMAIN:?}"
cd "$SERVO_SOURCE"
scratch=$(mktemp -d /tmp/servo-test.XXXXXX)
trap 'rm -rf "$scratch"' EXIT
configs="$SERVO_SOURCE/tests/services/configs"

fail() { echo "FAIL: $*" >&2; exit 1; }

# json FILE EXPR: a value out of a JSON file (python3 is on every machine here).
json() { python3 -c "import json,sys; d=json.load(open(sys.argv[1])); print(eval(sys.argv[2]))" "$1" "$2"; }
