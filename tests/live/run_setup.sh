# npm ci here, only if node_modules is missing: Foxglove's client, IDL parser and MCAP reader.
set -euo pipefail
cd "$(dirname "$0")"
# ctest may start several of these at once: one npm ci at a time.
exec 9>"${TMPDIR:-/tmp}/servo-live-npm-ci.lock"
flock -w 600 9 || { echo "FAIL: timed out waiting for the npm lock" >&2; exit 1; }
if [[ -f node_modules/@foxglove/ws-protocol/package.json && -f node_modules/ws/package.json &&
      -f node_modules/@mcap/core/package.json ]]; then
  echo "node_modules present"
  exit 0
fi
timeout 600 npm ci --no-audit --no-fund
