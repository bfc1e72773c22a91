#!/usr/bin/env bash
# Fails naming every Fast DDS shared-memory segment that no live process
# holds: a participant's data segment (fastrtps_<16 hex>) whose owner lock
# (_el) nobody holds, a port (fastrtps_port<N>) whose reader locks (_el, _sl)
# exist and nobody holds, or either without any lock file that no live
# process maps. The same rule as servo::dds::clean_stale_shm_segments (and
# `fastdds shm clean`), checked without removing anything. A test calls it at
# its end, after its processes are gone:
#   bash tests/shm/no_leftover_segments.sh [--since FILE] [--domain D] [--dir DIR]
# --since FILE: only segments changed after FILE was (touch it when the test
# starts: what other engineers' runs left before is not the test's).
# --domain D: only ports of DDS domain D (fastrtps_port<7400 + 250 D + 0..249>),
# so that other tests' ports changed meanwhile are not counted; data segments
# carry no domain and are still all counted. Files younger than 2 s are
# skipped (their owner may not have locked them yet).
set -euo pipefail
dir=/dev/shm
since=
domain=
while [ $# -gt 0 ]; do
  case $1 in
    --since) since=$2; shift 2 ;;
    --dir) dir=$2; shift 2 ;;
    --domain) domain=$2; shift 2 ;;
    *) echo "usage: $0 [--since FILE] [--domain D] [--dir DIR]" >&2; exit 2 ;;
  esac
done
[ -z "$since" ] || [ -e "$since" ] || { echo "$0: --since $since: no such file" >&2; exit 2; }
[ -z "$domain" ] || [[ $domain =~ ^[0-9]+$ ]] || { echo "$0: --domain $domain: not a number" >&2; exit 2; }

# Locked by someone alive: an exclusive flock on it fails. Opened read-only
# without creating it (flock(1) FILE would create a missing one).
locked() {
  local fd rc=1
  { exec {fd}<"$1"; } 2>/dev/null || return 1
  flock -n -x "$fd" || rc=0
  exec {fd}<&-
  return $rc
}

mapped=$(cat /proc/[0-9]*/maps 2>/dev/null | grep -o "$dir/fastrtps_[0-9a-z_]*" | sort -u || true)
now=$(date +%s)
leftovers=()
for f in "$dir"/fastrtps_*; do
  [ -f "$f" ] || continue
  name=${f##*/}
  case $name in
    fastrtps_port*_el | fastrtps_port*_sl | fastrtps_*_el) continue ;;
  esac
  [[ $name =~ ^fastrtps_([0-9a-f]{16}|port[0-9]+)$ ]] || continue
  if [ -n "$domain" ] && [[ $name =~ ^fastrtps_port([0-9]+)$ ]]; then
    [ $(((BASH_REMATCH[1] - 7400) / 250)) = "$domain" ] && [ "${BASH_REMATCH[1]}" -ge 7400 ] || continue
  fi
  [ -z "$since" ] || [ "$f" -nt "$since" ] || continue
  # Gone meanwhile (another process's cleaner): nothing left to report.
  changed=$(stat -c %Z "$f" 2>/dev/null) || continue
  [ $((now - changed)) -ge 2 ] || continue
  locks=0 held=0
  for l in "${f}_el" "${f}_sl"; do
    [ -e "$l" ] || continue
    locks=1
    locked "$l" && held=1
  done
  if [ $locks = 0 ]; then
    grep -qxF "$f" <<< "$mapped" && held=1
  fi
  [ $held = 1 ] || leftovers+=("$name ($(stat -c %s "$f" 2>/dev/null || echo ?) bytes, changed $(stat -c %y "$f" 2>/dev/null | cut -d. -f1))")
done

if [ ${#leftovers[@]} -gt 0 ]; then
  echo "FAIL: ${#leftovers[@]} Fast DDS shared-memory segment(s) in $dir held by no live process:" >&2
  printf '  %s\n' "${leftovers[@]}" >&2
  exit 1
fi
echo "no leftover Fast DDS segment in $dir${since:+ changed since $since}${domain:+ (ports of domain $domain)}"
