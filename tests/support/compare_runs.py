"""compare_runs.py A B: the load position of every controller's run in
directory B equals A's at every sample (|diff| <= 1e-12 rad), and so do the
metrics. A is servo-experiment's output, B servo-launch's (or two launches)."""
import csv
import json
import sys

a_dir, b_dir = sys.argv[1], sys.argv[2]
a = json.load(open(f"{a_dir}/metrics.json"))["controllers"]
b = json.load(open(f"{b_dir}/metrics.json"))["controllers"]
assert sorted(a) == sorted(b) and a, (sorted(a), sorted(b))
for cid in a:
    x = list(csv.DictReader(open(f"{a_dir}/{cid}.csv")))
    y = list(csv.DictReader(open(f"{b_dir}/{cid}.csv")))
    assert len(x) == len(y) > 0, (cid, len(x), len(y))
    worst = max(abs(float(p["load_position"]) - float(q["load_position"])) for p, q in zip(x, y))
    assert worst <= 1e-12, f"{cid}: load position differs by {worst} rad"
    for m, v in a[cid].items():
        assert abs(v - b[cid][m]) <= 1e-12 * max(1.0, abs(v)), f"{cid} {m}: {v} vs {b[cid][m]}"
    print(f"{cid}: {len(x)} samples, max |diff| {worst:.3g} rad, rmse {a[cid]['rmse_deg']:.6g} deg both")
