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
python3 - "$scratch" "$controllers" <<'PY'
import csv, json, sys
root, ids = sys.argv[1], sys.argv[2].split(",")
a = json.load(open(f"{root}/processes/metrics.json"))["controllers"]
b = json.load(open(f"{root}/node/metrics.json"))["controllers"]
for cid in ids:
    x = list(csv.DictReader(open(f"{root}/processes/{cid}.csv")))
    y = list(csv.DictReader(open(f"{root}/node/{cid}.csv")))
    assert len(x) == len(y) == 3000, (cid, len(x), len(y))
    worst = max(abs(float(p["load_position"]) - float(q["load_position"])) for p, q in zip(x, y))
    assert worst <= 1e-12, f"{cid}: load position differs by {worst} rad"
    assert a[cid]["fault_time_s"] == -1, (cid, a[cid])
    for m, v in a[cid].items():
        assert abs(v - b[cid][m]) <= 1e-12 * max(1.0, abs(v)), f"{cid} {m}: {v} vs {b[cid][m]}"
    print(f"{cid}: {len(x)} samples, max |diff| {worst:.3g} rad, rmse {a[cid]['rmse_deg']:.6g} deg both")
PY
cycles=$(/usr/bin/python3 -c "
import yaml; e = yaml.safe_load(open('$experiment'))
print(round(e['duration_s'] / e['base_period_s']))")
/usr/bin/python3 "$SERVO_SOURCE/tests/can/check_candump.py" "$scratch/node_bus.log" --node 1 \
  --cycles "$cycles"
echo "PASS"
