# Shared by the node tests: the tests' library, the DDS domain, their configs.
source "$(dirname "${BASH_SOURCE[0]}")/../support/common.sh"
: "${SERVO_DDS_DOMAIN:?}"
configs="$SERVO_SOURCE/tests/node/configs"
