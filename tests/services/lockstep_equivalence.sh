# servo-launch on sim_lockstep (or the system file given: sim_node_lockstep
# for servo-node) with sine.yaml gives the same load position as
# servo-experiment at every sample (|diff| <= 1e-12 rad), for every
# controller, and the same metrics.
source "$(dirname "$0")/common.sh"
system=${1:-config/system/sim_lockstep.yaml}
"$SERVO_BIN/servo-experiment" --config config/experiments/sine.yaml --out "$scratch/inproc" --quiet
timeout 500 "$SERVO_BIN/servo-launch" --system "$system" \
  --experiment config/experiments/sine.yaml --out "$scratch/dds"
python3 - "$scratch" <<'PY'
import csv, json, sys
root = sys.argv[1]
a = json.load(open(f"{root}/inproc/metrics.json"))["controllers"]
b = json.load(open(f"{root}/dds/metrics.json"))["controllers"]
assert sorted(a) == sorted(b) == ["dsc", "dsftsc", "dsftsc_feso", "pid"], (sorted(a), sorted(b))
for cid in a:
    x = list(csv.DictReader(open(f"{root}/inproc/{cid}.csv")))
    y = list(csv.DictReader(open(f"{root}/dds/{cid}.csv")))
    assert len(x) == len(y) == 10000, (cid, len(x), len(y))
    worst = max(abs(float(p["load_position"]) - float(q["load_position"])) for p, q in zip(x, y))
    assert worst <= 1e-12, f"{cid}: load position differs by {worst} rad"
    for m, v in a[cid].items():
        assert abs(v - b[cid][m]) <= 1e-12 * max(1.0, abs(v)), f"{cid} {m}: {v} vs {b[cid][m]}"
    print(f"{cid}: {len(x)} samples, max |diff| {worst:.3g} rad, rmse {a[cid]['rmse_deg']:.6g} deg both")
PY
echo "PASS"
