# servo-recorder refuses bad command lines and configurations with status 2 and a reason, before
# it creates a file or a DDS participant; --help exits 0.
source "$(dirname "$0")/common.sh"
rec="$SERVO_BIN/servo-recorder"
sys=config/system/sim_lockstep.yaml
exp="$configs/sine_3s.yaml"
"$rec" --help | grep -q "usage: servo-recorder" || fail "--help"

expect_refusal() {  # expect_refusal REASON ARGS...
  local reason="$1" status=0
  shift
  "$rec" "$@" >"$scratch/out.log" 2>&1 || status=$?
  ((status == 2)) || { cat "$scratch/out.log"; fail "'$*' exited with $status, not 2"; }
  grep -q -- "$reason" "$scratch/out.log" || { cat "$scratch/out.log"; fail "'$*': no '$reason'"; }
  echo "refused: $* ($reason)"
}
expect_refusal "--out is required" --system "$sys" --experiment "$exp"
expect_refusal "--system is required" --experiment "$exp" --out "$scratch/a.mcap"
expect_refusal "unknown option --bogus" --system "$sys" --experiment "$exp" --out "$scratch/a.mcap" --bogus 1
expect_refusal "needs a number" --system "$sys" --experiment "$exp" --out "$scratch/a.mcap" --max-file-mb -3
expect_refusal "is not a controller of" --system "$sys" --experiment "$exp" --out "$scratch/a.mcap" \
  --controllers dsftsc_feso,nobody
expect_refusal "refused configuration" --system "$sys" --experiment "$scratch/missing.yaml" \
  --out "$scratch/a.mcap"
[ -z "$(ls "$scratch"/*.mcap 2>/dev/null)" ] || fail "a refused command line created a file"
echo "PASS"
