# servo-launch refuses a bad command line with status 2 and a reason naming what is wrong,
# before it starts a process or writes a file; --help exits 0.
source "$(dirname "$0")/../support/common.sh"
launch="$SERVO_BIN/servo-launch"
sys=config/system/sim_lockstep.yaml

"$launch" --help | grep -q "usage: servo-launch \[OPTIONS\]" || fail "--help"

expect_refusal() { expect_refusal_of "$launch" "$@"; }  # expect_refusal REASON ARGS...
out=(--out "$scratch/run")
expect_refusal "unknown controller 'bogus'; config/experiments/sine.yaml has: dsc, dsftsc, dsftsc_feso, pid" \
  --system "$sys" "${out[@]}" --controllers bogus
expect_refusal "unknown controller 'nobody'" --system "$sys" "${out[@]}" --controllers pid,nobody
expect_refusal "--controllers needs at least one id" --system "$sys" "${out[@]}" --controllers ""
expect_refusal "--controllers: 1 required" --system "$sys" "${out[@]}" --controllers ,
# No --system: $SERVO_SYSTEM, else servo.env's SERVO_SYSTEM, and the refusal says which.
SERVO_SYSTEM="$scratch/none.yaml" expect_refusal "none.yaml: cannot open the file (the system taken from \$SERVO_SYSTEM)" "${out[@]}"
printf 'SERVO_SYSTEM=%s\n' "$scratch/installed.yaml" >"$scratch/servo.env"
SERVO_ENV_FILE="$scratch/servo.env" expect_refusal "installed.yaml: cannot open the file (the system taken from SERVO_SYSTEM in $scratch/servo.env)" "${out[@]}"
SERVO_ENV_FILE="$scratch/servo.env" SERVO_SYSTEM="$PWD/$sys" "$launch" --check "${out[@]}" >"$scratch/check.log" 2>&1 ||
  { cat "$scratch/check.log"; fail "--check of \$SERVO_SYSTEM"; }
expect_refusal "unknown option --bogus" --system "$sys" "${out[@]}" --bogus
expect_refusal "--plots requires --trace" --system "$sys" "${out[@]}" --plots "$scratch/p"
expect_refusal "--allow-recorder-loss requires --trace" --system "$sys" "${out[@]}" --allow-recorder-loss
expect_refusal "File does not exist" --system "$scratch/missing.yaml" "${out[@]}"
[ ! -e "$scratch/run" ] || fail "a refused command line created the output directory"

# --check reads every file each process would read (each run with --check) and runs nothing.
"$launch" --check --system "$sys" "${out[@]}" >"$scratch/check.log" 2>&1 ||
  { cat "$scratch/check.log"; fail "--check of the shipped system"; }
grep -q "servo-launch: configuration good (config/system/sim_lockstep.yaml" "$scratch/check.log" ||
  { cat "$scratch/check.log"; fail "--check said nothing good"; }
for service in servo-supervisor servo-observer servo-controller servo-rig-sim; do
  grep -q "$service.*: configuration good" "$scratch/check.log" || fail "--check did not check $service"
done
"$launch" --check --system config/system/sim_node_lockstep.yaml "${out[@]}" >"$scratch/check.log" 2>&1 ||
  { cat "$scratch/check.log"; fail "--check of the node system"; }
grep -q "servo-node --id .*: configuration good" "$scratch/check.log" || fail "--check did not check servo-node"
# A service's own file broken: its refusal, and 2.
cp -r config "$scratch/config"
sed -i 's/^watchdog_periods:/watchdog_period:/' "$scratch/config/services/supervisor.yaml"
grep -q '^watchdog_period:' "$scratch/config/services/supervisor.yaml" || fail "the test's edit did not apply"
expect_refusal "supervisor.yaml: key 'watchdog_period'" --check --system "$scratch/config/system/sim_lockstep.yaml" \
  --experiment "$scratch/config/experiments/sine.yaml" "${out[@]}"
[ ! -e "$scratch/run" ] || fail "--check created the output directory"
echo "PASS"
