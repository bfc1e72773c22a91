# The registry's example law (pd, common/control/pd_law.cpp) run by the
# programs as any shipped law is: servo-experiment in process, and
# servo-launch on the system file given (sim_node_lockstep: servo-node;
# sim_lockstep: one servo-controller a controller) give the same load
# position at every sample (|diff| <= 1e-12 rad) and the same metrics, and
# the run tracks the sine with the lag of a type-1 loop, A w / kp at most.
source "$(dirname "$0")/common.sh"
system=${1:?the system file}
# The shipped files with pd among the controllers, their relative paths
# made absolute for the scratch copies.
absolute="s|\.\./|$SERVO_SOURCE/config/|"
sed -e "$absolute" -e 's/^controllers: .*/controllers: [pd, pid]/' "$system" > "$scratch/system.yaml"
sed -e "$absolute" -e 's/^controllers: .*/controllers: [pd, pid]/' \
  config/experiments/sine.yaml > "$scratch/sine.yaml"
grep -q '^controllers: \[pd, pid\]' "$scratch/system.yaml" || fail "no controllers line in $system"
"$SERVO_BIN/servo-experiment" --config "$scratch/sine.yaml" --out "$scratch/inproc" \
  --controllers pd --quiet
timeout 250 "$SERVO_BIN/servo-launch" --system "$scratch/system.yaml" \
  --experiment "$scratch/sine.yaml" --out "$scratch/dds" --controllers pd --quiet
python3 - "$scratch" config/controllers/paper_6_1.yaml <<'PY'
import csv, json, math, sys, yaml
root, controller_set = sys.argv[1], sys.argv[2]
a = json.load(open(f"{root}/inproc/metrics.json"))["controllers"]
b = json.load(open(f"{root}/dds/metrics.json"))["controllers"]
assert sorted(a) == sorted(b) == ["pd"], (sorted(a), sorted(b))
x = list(csv.DictReader(open(f"{root}/inproc/pd.csv")))
y = list(csv.DictReader(open(f"{root}/dds/pd.csv")))
assert len(x) == len(y) == 10000, (len(x), len(y))
worst = max(abs(float(p["load_position"]) - float(q["load_position"])) for p, q in zip(x, y))
assert worst <= 1e-12, f"pd: load position differs by {worst} rad"
for m, v in a["pd"].items():
    assert abs(v - b["pd"][m]) <= 1e-12 * max(1.0, abs(v)), f"pd {m}: {v} vs {b['pd'][m]}"
# At steady state x' = x_d' and the kd term vanishes: e = x_d' / kp, whose
# peak on the sine is A w / kp (2.356 deg for kp = 40 /s; measured 2.357).
kp = yaml.safe_load(open(controller_set))["pd"]["kp_per_s"]
ref = yaml.safe_load(open(f"{root}/sine.yaml"))["reference"]
lag_deg = math.degrees(ref["amplitude_rad"] * ref["frequency_rad_s"] / kp)
peak = a["pd"]["mae_deg"]
assert abs(peak - lag_deg) <= 0.03 * lag_deg, f"pd: peak error {peak} deg, type-1 lag {lag_deg} deg"
assert a["pd"]["fault_time_s"] < 0, a["pd"]
print(f"pd: {len(x)} samples, max |diff| {worst:.3g} rad, peak error {peak:.6g} deg "
      f"(lag A w / kp {lag_deg:.6g}), rmse {a['pd']['rmse_deg']:.6g} deg both")
PY
echo "PASS"
