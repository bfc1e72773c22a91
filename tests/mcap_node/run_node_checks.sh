#!/usr/bin/env bash
# Glue between ctest, servo-trace-selftest and the Node.js MCAP checks.
#
#   run_node_checks.sh setup                      npm ci here, only if node_modules is missing
#   run_node_checks.sh indexed SELFTEST WORKDIR   zstd/lz4/none files decode exactly; corruption
#                                                 and wrong counts are caught
#   run_node_checks.sh rotated SELFTEST WORKDIR   a size-rotated run: every file complete
#   run_node_checks.sh kill    SELFTEST WORKDIR   SIGKILL mid-run: completed chunks stream-read
#   run_node_checks.sh sigterm SELFTEST WORKDIR   SIGTERM mid-run: a complete indexed file
#
# Every wait is bounded, and only the PID this script started is ever signalled.
set -euo pipefail

here="$(cd "$(dirname "$0")" && pwd)"
mode="${1:?mode}"

fail() {
  echo "FAIL: $*" >&2
  exit 1
}

setup() {
  cd "$here"
  # ctest may start several of these at once: one npm ci at a time.
  exec 9>"${TMPDIR:-/tmp}/servo-mcap-node-npm-ci.lock"
  flock -w 600 9 || fail "timed out waiting for the npm lock"
  if [[ -f node_modules/@mcap/core/package.json && -f node_modules/@foxglove/omgidl-serialization/package.json ]]; then
    echo "node_modules present"
    return
  fi
  timeout 600 npm ci --no-audit --no-fund
}

selftest="${2:-}"
work="${3:-}"
if [[ $mode != setup ]]; then
  [[ -x $selftest ]] || fail "selftest binary '$selftest' not found"
  [[ -n $work ]] || fail "no work directory"
  rm -rf "$work"
  mkdir -p "$work"
fi

check_trace() { node "$here/check_trace.mjs" "$@"; }
check_stream() { node "$here/check_stream.mjs" "$@"; }

indexed() {
  for compression in zstd lz4 none; do
    local stem="$work/$compression/run"
    mkdir -p "$work/$compression"
    "$selftest" write "$stem" --compression "$compression" --cycles 3000 --chunk-size 16384 >/dev/null
    check_trace "$stem"_*.mcap --expect-counts "$(cat "$stem.expected.json")" \
      --csv "$stem.expected.csv" >"$stem.summary.json" ||
      fail "$compression: check_trace rejected the file"
    grep -q '"ok": true' "$stem.summary.json" || fail "$compression: no ok summary"
    check_stream "$stem"_000.mcap --expect-contiguous >"$stem.stream.json" ||
      fail "$compression: stream read failed"
    grep -q '"complete": true' "$stem.stream.json" || fail "$compression: stream not complete"
    echo "$compression: indexed and streamed read OK"
  done

  # The checks must be able to fail: a flipped byte mid-file and a wrong count.
  local good="$work/zstd/run_000.mcap" bad="$work/corrupt.mcap"
  cp "$good" "$bad"
  local middle=$(($(stat -c %s "$bad") / 2))
  local byte
  byte=$(od -An -tu1 -j "$middle" -N1 "$bad" | tr -d ' ')
  printf "$(printf '\\%03o' $(((byte + 1) % 256)))" |
    dd of="$bad" bs=1 seek="$middle" conv=notrunc status=none
  if check_trace "$bad" >/dev/null 2>&1; then fail "corrupted file passed check_trace"; fi
  if check_trace "$good" --expect-counts '{"/servo/sample": 1, "/servo/rig_state": 750}' \
    >/dev/null 2>&1; then
    fail "wrong expected count passed check_trace"
  fi
  echo "corruption and wrong counts are detected"
}

rotated() {
  local stem="$work/run"
  "$selftest" write "$stem" --compression lz4 --cycles 8000 --chunk-size 8192 \
    --max-file-bytes 65536 >/dev/null
  local files=("$stem"_*.mcap)
  ((${#files[@]} >= 3)) || fail "expected at least 3 rotated files, got ${#files[@]}"
  check_trace "${files[@]}" --expect-counts "$(cat "$stem.expected.json")" \
    --csv "$stem.expected.csv" >"$stem.summary.json" || fail "check_trace rejected the rotated run"
  echo "rotated run of ${#files[@]} files OK"
}

# Starts the slow writer in the background; sets writer_pid and trace_file.
start_slow_writer() {
  local stem="$work/run"
  "$selftest" slow "$stem" --period-us 1000 --chunk-size 2048 --max-seconds 120 \
    >"$work/writer.log" 2>&1 &
  writer_pid=$!
  trace_file="${stem}_000.mcap"
  trap 'kill -KILL "$writer_pid" 2>/dev/null || true' EXIT
}

# Polls (at most ~60 s) until the stream reader sees at least $1 chunks in the live file.
wait_for_chunks() {
  local wanted="$1"
  for _ in $(seq 1 300); do
    kill -0 "$writer_pid" 2>/dev/null || fail "writer exited early: $(cat "$work/writer.log")"
    if [[ -s $trace_file ]] && check_stream "$trace_file" --min-chunks "$wanted" >/dev/null 2>&1; then
      return 0
    fi
    sleep 0.2
  done
  fail "the writer did not complete $wanted chunks in time"
}

kill_test() {
  start_slow_writer
  wait_for_chunks 3
  kill -KILL "$writer_pid"
  local status=0
  wait "$writer_pid" || status=$?
  trap - EXIT
  ((status == 137)) || fail "writer ended with status $status, not by SIGKILL"

  check_stream "$trace_file" --min-chunks 3 --min-messages 100 --expect-contiguous \
    >"$work/stream.json" || { cat "$work/stream.json"; fail "stream read of the killed file failed"; }
  grep -q '"truncated": true' "$work/stream.json" || fail "killed file unexpectedly complete"
  if check_trace "$trace_file" >/dev/null 2>&1; then fail "unfinished file passed the indexed check"; fi
  echo "SIGKILLed writer: $(grep -m1 '"messages"' "$work/stream.json" | tr -d ' ,') read from completed chunks"
}

sigterm_test() {
  start_slow_writer
  wait_for_chunks 2
  kill -TERM "$writer_pid"
  local status=0
  for _ in $(seq 1 100); do
    kill -0 "$writer_pid" 2>/dev/null || break
    sleep 0.1
  done
  wait "$writer_pid" || status=$?
  trap - EXIT
  ((status == 0)) || fail "writer exited with $status after SIGTERM: $(cat "$work/writer.log")"
  check_trace "$trace_file" >"$work/summary.json" || fail "file closed on SIGTERM is not valid"
  check_stream "$trace_file" --expect-contiguous >"$work/stream.json" || fail "stream read failed"
  grep -q '"complete": true' "$work/stream.json" || fail "stream read found no footer"
  echo "SIGTERMed writer left a complete indexed file"
}

case "$mode" in
  setup) setup ;;
  indexed) indexed ;;
  rotated) rotated ;;
  kill) kill_test ;;
  sigterm) sigterm_test ;;
  *) fail "unknown mode $mode" ;;
esac
