# Shared by the security tests: the tests' library, the DDS domain, fresh
# credentials and secured system files.
source "$(dirname "${BASH_SOURCE[0]}")/../support/common.sh"
: "${SERVO_DDS_DOMAIN:?}"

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
