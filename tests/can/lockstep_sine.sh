# servo-launch on can_sim_lockstep (the simulated CiA 402 drive behind
# servo-can-bridge over a 1 Mbit/s bit-timed virtual bus) tracks the sine as
# sim_lockstep does: every controller's RMSE within 10 % of the simulated
# rig's. The bridge's candump log of the run is then read back with
# python3-can (check_candump.py): NMT start, the SDO writes of the PDO map,
# the CiA 402 enable sequence before torque, one SYNC a cycle and the TPDOs
# after each.
# Debian's python3-can is for /usr/bin/python3 (not a pyenv python3 on PATH).
# Usage: lockstep_sine.sh EXPERIMENT CONTROLLERS (comma-separated)
source "$(dirname "$0")/common.sh"
experiment=${1:-$configs/sine_short.yaml}
controllers=${2:-dsftsc_feso}
log="$scratch/bridge.log"
can_system lockstep "candump_log: $log" "simulated_drive: {inject: []}"

timeout 600 "$SERVO_BIN/servo-launch" --system config/system/sim_lockstep.yaml \
  --experiment "$experiment" --out "$scratch/sim" --controllers "$controllers"
timeout 900 "$SERVO_BIN/servo-launch" --system "$scratch/system.yaml" \
  --experiment "$experiment" --out "$scratch/can" --controllers "$controllers"
IFS=, read -ra ids <<< "$controllers"
for id in "${ids[@]}"; do
  sim=$(json "$scratch/sim/metrics.json" "d['controllers']['$id']['rmse_deg']")
  can=$(json "$scratch/can/metrics.json" "d['controllers']['$id']['rmse_deg']")
  fault=$(json "$scratch/can/metrics.json" "d['controllers']['$id']['fault_time_s']")
  echo "$id: RMSE sim_lockstep $sim deg, can_sim_lockstep $can deg"
  [ "$fault" = -1 ] || fail "$id faulted at $fault s over CAN"
  python3 -c "import sys; sys.exit(0 if abs($can - $sim) <= 0.10 * $sim else 1)" ||
    fail "$id: CAN RMSE $can deg is not within 10 % of $sim deg"
done
# The log is the last run's (each run starts its own bridge).
cycles=$(/usr/bin/python3 -c "
import yaml; e = yaml.safe_load(open('$experiment'))
print(round(e['duration_s'] / e['base_period_s']))")
/usr/bin/python3 "$SERVO_SOURCE/tests/can/check_candump.py" "$log" --node 1 --cycles "$cycles"
echo "PASS"
