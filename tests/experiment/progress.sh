# servo-experiment's progress line: on stderr when it is a terminal (script(1) gives it one),
# never when stderr is a pipe or with --quiet; the table on stdout is the same either way.
source "$(dirname "$0")/../support/common.sh"
run=("$SERVO_BIN/servo-experiment" --config config/experiments/sine.yaml --out "$scratch/out"
  --controllers dsftsc_feso)

timeout 60 script -qec "${run[*]}" "$scratch/tty" >/dev/null
grep -aEq $'\rsine  dsftsc_feso  cycle [0-9]+/10000  [0-9]+%' "$scratch/tty" ||
  { cat -v "$scratch/tty"; fail "no progress line on a terminal"; }
grep -aq "dsftsc_feso        0.00889214" "$scratch/tty" || fail "the table is not there on a terminal"

timeout 60 script -qec "${run[*]} --quiet" "$scratch/quiet" >/dev/null
grep -aq "cycle" "$scratch/quiet" && { cat -v "$scratch/quiet"; fail "a progress line with --quiet"; }

timeout 60 "${run[@]}" >"$scratch/stdout" 2>"$scratch/stderr"
grep -q "cycle" "$scratch/stderr" && { cat -v "$scratch/stderr"; fail "a progress line on a pipe"; }
grep -q "dsftsc_feso        0.00889214" "$scratch/stdout" || fail "the table on a pipe"
echo "PASS"
