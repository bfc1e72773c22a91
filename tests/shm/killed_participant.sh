#!/usr/bin/env bash
# A participant killed by SIGKILL leaves its Fast DDS segments in /dev/shm;
# the next cleaner removes them (servo::dds::clean_stale_shm_segments_once,
# which servo-launch runs before its children start; the peer runs it with
# SERVO_TEST_PEER_CLEAN_SHM=1) and leaves a live participant's alone.
# The victim and the cleaner in DDS domain $1 (230), the survivor in $2
# (232): two live peers of one domain discover each other and may map each
# other's segment (then the victim's stays held by the survivor after the
# kill: the leftover check found nothing in 4 of 8 runs). The cleaner works
# across domains, so the survivor's files still show it leaves live ones.
set -euo pipefail
: "${SERVO_TEST_PEER:?}" "${SERVO_TEST_PROFILE:?}"
domain=${1:?usage: $0 DOMAIN SURVIVOR_DOMAIN}
survivor_domain=${2:?usage: $0 DOMAIN SURVIVOR_DOMAIN}
here=$(cd "$(dirname "$0")" && pwd)
scratch=$(mktemp -d /tmp/shm-test.XXXXXX)
started=()
cleanup() {
  local p
  for p in "${started[@]}"; do kill -TERM "$p" 2>/dev/null || true; done
  for p in "${started[@]}"; do
    for _ in $(seq 1 50); do kill -0 "$p" 2>/dev/null || break; sleep 0.1; done
    kill -KILL "$p" 2>/dev/null || true
    wait "$p" 2>/dev/null || true
  done
  rm -rf "$scratch"
}
trap cleanup EXIT
fail() {
  echo "FAIL: $*" >&2
  for f in "$scratch"/*.log; do [ -e "$f" ] && { echo "--- ${f##*/}"; tail -n 10 "$f"; } >&2; done
  exit 1
}
touch "$scratch/mark"

# start NAME DOMAIN: a peer with a participant; its pid in $pid.
start() {
  "$SERVO_TEST_PEER" "$2" "$SERVO_TEST_PROFILE" > "$scratch/$1.log" 2>&1 &
  pid=$!
  started+=("$pid")
}
# The Fast DDS files a process maps: its data segment, its ports.
shm_of() { grep -o '/dev/shm/fastrtps_[0-9a-z]*' "/proc/$1/maps" 2>/dev/null | sort -u || true; }
# Waits (10 s at most) until process $1 maps a data segment and a port.
wait_mapped() {
  for _ in $(seq 1 100); do
    kill -0 "$1" 2>/dev/null || fail "process $1 exited"
    local m
    m=$(shm_of "$1")
    grep -q 'fastrtps_[0-9a-f]\{16\}$' <<< "$m" && grep -q 'fastrtps_port' <<< "$m" && return 0
    sleep 0.1
  done
  fail "process $1 mapped no Fast DDS segment and port within 10 s"
}
locked() {
  local fd rc=1
  { exec {fd}<"$1"; } 2>/dev/null || return 1
  flock -n -x "$fd" || rc=0
  exec {fd}<&-
  return $rc
}

start victim "$domain"
victim=$pid
wait_mapped "$victim"
victim_files=$(shm_of "$victim")
start survivor "$survivor_domain"
survivor=$pid
wait_mapped "$survivor"
survivor_files=$(shm_of "$survivor")
echo "victim $victim maps:" $victim_files
echo "survivor $survivor maps:" $survivor_files

kill -KILL "$victim"
wait "$victim" 2>/dev/null || true
inode() { stat -c %i "$1" 2>/dev/null || echo gone; }
declare -A victim_inode
for f in $victim_files; do
  [ -e "$f" ] || fail "$f went with the killed process: nothing was left to clean"
  victim_inode[$f]=$(inode "$f")
done
echo "left behind by the killed process:" $(ls -d $victim_files)

# The leftover check sees them, by name (segments ripen 2 s after creation).
sleep 2.2
if bash "$here/no_leftover_segments.sh" --since "$scratch/mark" --domain "$domain" 2> "$scratch/leftover.txt"; then
  fail "no_leftover_segments.sh found nothing after a SIGKILL"
fi
for f in $victim_files; do
  grep -q "${f##*/} " "$scratch/leftover.txt" || fail "no_leftover_segments.sh did not name ${f##*/}: $(cat "$scratch/leftover.txt")"
done
grep -q "$(grep -o 'fastrtps_[0-9a-f]\{16\}' <<< "$survivor_files" | head -1)" "$scratch/leftover.txt" &&
  fail "no_leftover_segments.sh named the live survivor's segment"

# A new process cleans before its participant starts.
SERVO_TEST_PEER_CLEAN_SHM=1 start cleaner "$domain"
cleaner=$pid
wait_mapped "$cleaner"
grep -Eq "removed [0-9]+ stale Fast DDS segment" "$scratch/cleaner.log" ||
  fail "the new participant logged no removal"
grep -E "removed [0-9]+ stale" "$scratch/cleaner.log"
# Gone, or (a port the cleaner took next) another file under that name.
for f in $victim_files; do
  [ "$(inode "$f")" != "${victim_inode[$f]}" ] || fail "$f of the killed process is still there"
done
kill -0 "$survivor" 2>/dev/null || fail "the survivor died"
for f in $survivor_files; do
  [ -e "$f" ] || fail "the live survivor's $f was removed"
done
for f in $(grep 'fastrtps_[0-9a-f]\{16\}$' <<< "$survivor_files"); do
  locked "${f}_el" || fail "the live survivor's ${f}_el is no longer locked"
done

# Clean exits leave nothing; with the killed one's files gone, nothing is left.
for p in "$survivor" "$cleaner"; do kill -TERM "$p"; done
for p in "$survivor" "$cleaner"; do
  for _ in $(seq 1 50); do kill -0 "$p" 2>/dev/null || break; sleep 0.1; done
done
sleep 2.2
bash "$here/no_leftover_segments.sh" --since "$scratch/mark" --domain "$domain" || fail "segments left after the test"
echo "PASS"
