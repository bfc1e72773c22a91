# servo-node hosting the CAN drive bridge (can_node_sim_lockstep) computes
# what the per-process CAN system (can_sim_lockstep) computes: the same load
# position at every sample (|diff| <= 1e-12 rad) and the same metrics, for
# each controller. The node's own candump log then reads back as the
# bridge's does (check_candump.py): NMT start, the SDO writes of the PDO map,
# the enable sequence before torque, one SYNC a cycle and the TPDOs after it.
source "$(dirname "$0")/common.sh"
experiment="$SERVO_SOURCE/tests/node/configs/sine_3s.yaml"
controllers=dsftsc_feso,pid
can_system_from can_sim_lockstep processes "simulated_drive: {inject: []}"
can_system_from can_node_sim_lockstep node "simulated_drive: {inject: []}" \
  "candump_log: $scratch/node_bus.log"

timeout 600 "$SERVO_BIN/servo-launch" --system "$scratch/processes.yaml" \
  --experiment "$experiment" --out "$scratch/processes" --controllers "$controllers"
timeout 600 "$SERVO_BIN/servo-launch" --system "$scratch/node.yaml" \
  --experiment "$experiment" --out "$scratch/node" --controllers "$controllers"
python3 "$SERVO_SOURCE/tests/support/compare_runs.py" "$scratch/processes" "$scratch/node"
python3 -c "
import json, sys
m = json.load(open('$scratch/node/metrics.json'))['controllers']
assert sorted(m) == sorted('$controllers'.split(',')), sorted(m)
assert all(c['fault_time_s'] == -1 for c in m.values()), m"
cycles=$(/usr/bin/python3 -c "
import yaml; e = yaml.safe_load(open('$experiment'))
print(round(e['duration_s'] / e['base_period_s']))")
/usr/bin/python3 "$SERVO_SOURCE/tests/can/check_candump.py" "$scratch/node_bus.log" --node 1 \
  --cycles "$cycles"
echo "PASS"
