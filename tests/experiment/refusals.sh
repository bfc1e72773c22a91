# servo-experiment refuses a bad command line with status 2 and the flag named, before it
# runs anything or writes a file.
source "$(dirname "$0")/../support/common.sh"
sine=config/experiments/sine.yaml

expect_refusal() {  # expect_refusal REASON ARGS...
  expect_refusal_of "$SERVO_BIN/servo-experiment" "$1" --out "$scratch/run" "${@:2}"
  [ ! -e "$scratch/run/metrics.json" ] || fail "'${*:2}' wrote metrics.json"
}

expect_refusal "--controllers: no controller 'foo' in $sine (it has: dsc, dsftsc, dsftsc_feso, pid)" \
  --config "$sine" --controllers foo
expect_refusal "--controllers: no controller 'PID' in $sine (it has: dsc, dsftsc, dsftsc_feso, pid) (did you mean 'pid'?)" \
  --config "$sine" --controllers dsc,PID
expect_refusal "--controllers: no controller 'bogus'" --config "$sine" --controllers bogus \
  --sweep rig_factors.load_inertia=1,2
expect_refusal "--speed-ki: needs a number >= 0, not '-5'" --config "$sine" --speed-ki -5
expect_refusal "--speed-ki: needs a number >= 0, not 'inf'" --config "$sine" --speed-ki inf
expect_refusal "--speed-ki: needs a number >= 0, not 'nan'" --config "$sine" --speed-ki nan
expect_refusal "--position-period: needs a positive number, not '0'" --config "$sine" \
  --position-period 0
expect_refusal "--sweep excludes --no-csv" --config "$sine" --no-csv --sweep rig_factors.load_inertia=1,2
expect_refusal "--position-period 0.0155: not a whole number of the experiment's 0.001 s cycles (15.5 cycles)" \
  --config "$sine" --position-period 0.0155

# The good ones still run: a whole position period and a ki of 0.
"$SERVO_BIN/servo-experiment" --config "$sine" --out "$scratch/ok" --controllers dsftsc \
  --position-period 0.02 --speed-ki 0 --quiet
[ -s "$scratch/ok/dsftsc.csv" ] || fail "the good command line wrote no dsftsc.csv"
# --no-csv: the same run and metrics, no CSV.
"$SERVO_BIN/servo-experiment" --config "$sine" --out "$scratch/no_csv" --controllers dsftsc \
  --position-period 0.02 --speed-ki 0 --quiet --no-csv
cmp -s "$scratch/ok/metrics.json" "$scratch/no_csv/metrics.json" || fail "--no-csv changed metrics.json"
[ ! -e "$scratch/no_csv/dsftsc.csv" ] || fail "--no-csv wrote dsftsc.csv"
echo "PASS"
