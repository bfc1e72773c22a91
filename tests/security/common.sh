# Shared by the security tests: where things are, a scratch dir with fresh
# credentials, the processes this test started (only those, ended on exit).
set -euo pipefail
: "${SERVO_BIN:?}" "${SERVO_SOURCE:?}" "${SERVO_DDS_DOMAIN:?}"
cd "$SERVO_SOURCE"
scratch=$(mktemp -d /tmp/servo-security.XXXXXX)
started=()
cleanup_hooks=()

stop_started() {
  local p alive
  for p in "${started[@]}"; do kill -TERM "$p" 2>/dev/null || true; done
  for _ in $(seq 1 50); do  # bounded: 5 s for a clean exit, then SIGKILL
    alive=0
    for p in "${started[@]}"; do kill -0 "$p" 2>/dev/null && alive=1; done
    [ $alive = 0 ] && break
    sleep 0.1
  done
  for p in "${started[@]}"; do kill -KILL "$p" 2>/dev/null || true; done
  for p in "${started[@]}"; do wait "$p" 2>/dev/null || true; done
  started=()
}
cleanup() {
  [ ${#started[@]} -eq 0 ] || stop_started
  local hook
  for hook in "${cleanup_hooks[@]}"; do $hook || true; done
  rm -rf "$scratch"
}
trap cleanup EXIT

show_logs() {
  local f
  for f in "$scratch"/*.log; do
    [ -e "$f" ] || continue
    echo "--- $(basename "$f")"
    tail -n 15 "$f"
  done
}
fail() {
  echo "FAIL: $*" >&2
  show_logs >&2
  exit 1
}

# credentials DIR: every role's identity, both CAs and governance documents.
credentials() {
  "$SERVO_SOURCE/deploy/security/make_credentials.sh" "$1" > "$scratch/credentials.log" 2>&1 ||
    { cat "$scratch/credentials.log"; fail "make_credentials.sh failed"; }
}

# secure_system SOURCE OUT CREDENTIALS PROTECTION [EXTRA_YAML]: SOURCE's system
# with its relative paths made absolute and a security block appended.
secure_system() {
  local source=$1 out=$2 dir=$3 protection=$4 extra=${5:-}
  local base
  base=$(cd "$(dirname "$source")" && pwd)
  # Startup: every pair of participants authenticates (DH and signatures);
  # on a loaded 2-core machine that takes tens of seconds.
  sed -E -e "s#^( *[a-z_]+: )([^/ ][^ ]*\.(yaml|xml))\$#\1$base/\2#" \
    -e "s#^startup_timeout_s: .*#startup_timeout_s: 120#" -e "s#^lockstep_timeout_s: .*#lockstep_timeout_s: 60#" \
    "$source" > "$out"
  printf 'security:\n  directory: %s\n  protection: %s\n%s' "$dir" "$protection" "$extra" >> "$out"
}

# value FILE KEY: the value of a key=value line.
value() { sed -n "s/^$2=//p" "$1" | head -n 1; }
