#!/usr/bin/env python3
"""servo-experiment as a whole process (start-up, the runs, the files), timed:
the sine's four controllers (4 x 10 s at 1 ms, issue 23's figure) N times
with the CSVs (the controllers on the machine's cores, and with --jobs 1: one
after the other) and N times with --no-csv, interleaved so that the machine's
load falls on both alike. Prints the median and best wall time, x real time
(simulated seconds / wall seconds), the CPU time (user + sys), and the CSV's
cost on its own: the difference of the two medians.

    python3 bench/experiment/experiment_speed.py [--runs N] [--build DIR]
        [--config FILE] [--before BIN [--before-tree DIR]]

--before BIN also times another servo-experiment (e.g. one built from an
earlier commit, CSV on: it need not know --no-csv) in the same interleaving,
and checks that its CSVs hold the same doubles as this build's and its
metrics.json the same bytes. Every run's metrics.json must equal the first's,
and --no-csv's must equal the CSV run's: a faster run that computes something
else is not a result.

A benchmark, not a test: the figures are this machine's and its load's.
"""
import argparse
import csv
import filecmp
import os
import shutil
import statistics
import struct
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def timed(argv, cwd=ROOT):
    """(wall s, CPU s) of one run of argv as a child process."""
    start = time.perf_counter()
    proc = subprocess.Popen(argv, cwd=cwd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    _, status, usage = os.wait4(proc.pid, 0)
    wall = time.perf_counter() - start
    proc.returncode = os.waitstatus_to_exitcode(status)
    if proc.returncode != 0:
        sys.exit(f"{' '.join(argv)} exited {proc.returncode}: {proc.stderr.read().decode()}")
    return wall, usage.ru_utime + usage.ru_stime


def simulated_seconds(out_dir):
    """The simulated time of every run in OUT_DIR: rows x period of each CSV."""
    total = 0.0
    for name in sorted(os.listdir(out_dir)):
        if not name.endswith(".csv"):
            continue
        with open(os.path.join(out_dir, name)) as f:
            rows = list(csv.reader(f))[1:]
        total += len(rows) * (float(rows[1][0]) - float(rows[0][0]))
    return total


def same_doubles(a_dir, b_dir):
    """None when every CSV of A_DIR holds the same text columns and bit-equal
    doubles as B_DIR's, else what differs."""
    names = sorted(n for n in os.listdir(a_dir) if n.endswith(".csv"))
    if names != sorted(n for n in os.listdir(b_dir) if n.endswith(".csv")):
        return f"different files: {names}"
    for name in names:
        with open(os.path.join(a_dir, name)) as f:
            a = list(csv.reader(f))
        with open(os.path.join(b_dir, name)) as f:
            b = list(csv.reader(f))
        if a[0] != b[0] or len(a) != len(b):
            return f"{name}: different header or row count"
        for k, (x, y) in enumerate(zip(a[1:], b[1:]), start=1):
            if len(x) != len(y):
                return f"{name} row {k}: {len(x)} against {len(y)} columns"
            for p, q in zip(x, y):
                if struct.pack("<d", float(p)) != struct.pack("<d", float(q)) and p != q:
                    return f"{name} row {k}: {p} against {q}"
    return None


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--runs", type=int, default=9, help="runs of each variant (default 9)")
    parser.add_argument("--build", default=os.path.join(ROOT, "build"), help="the build directory")
    parser.add_argument("--config", default="config/experiments/sine.yaml")
    parser.add_argument("--before", help="another servo-experiment to time beside this build's")
    parser.add_argument("--before-tree", default=ROOT,
                        help="the checkout --before runs in, for its config files (default: this "
                        "one); e.g. `git archive REV config | tar -x -C DIR`")
    args = parser.parse_args()
    binary = os.path.join(args.build, "bin", "servo-experiment")
    scratch = tempfile.mkdtemp(prefix="servo-experiment-speed.")
    try:
        # (key, label, program, extra arguments); each variant's first run is kept in
        # scratch/KEY to be compared, the later ones overwrite scratch/KEY.again.
        # The controllers run on the machine's cores unless --jobs 1 (one after the other).
        variants = [("csv", "CSV on", binary, []), ("no_csv", "--no-csv", binary, ["--no-csv"]),
                    ("jobs1", "CSV on, --jobs 1", binary, ["--jobs", "1"])]
        if args.before:
            variants.append(("before", f"before ({args.before}), CSV on", args.before, []))
        times = {key: [] for key, _, _, _ in variants}
        load_before = os.getloadavg()
        for run in range(args.runs):
            for key, label, program, extra in variants:
                first = os.path.join(scratch, key)
                out = first if run == 0 else first + ".again"
                cwd = args.before_tree if key == "before" else ROOT
                times[key].append(timed([program, "--config", args.config, "--out", out, "--quiet",
                                         *extra], cwd))
                if run > 0 and not filecmp.cmp(f"{out}/metrics.json", f"{first}/metrics.json",
                                               shallow=False):
                    sys.exit(f"{label}: run {run + 1}'s metrics.json differs from the first's")
        load_after = os.getloadavg()
        ours = os.path.join(scratch, "csv")
        for key, label, _, _ in variants:
            if not filecmp.cmp(f"{ours}/metrics.json", os.path.join(scratch, key, "metrics.json"),
                               shallow=False):
                sys.exit(f"{label}: metrics.json differs from this build's with the CSVs")
        if args.before:
            differs = same_doubles(ours, os.path.join(scratch, "before"))
            if differs:
                sys.exit(f"the CSVs of --before and this build differ: {differs}")
        simulated = simulated_seconds(ours)

        print(f"servo-experiment --config {args.config} --quiet, {args.runs} runs of each, "
              f"interleaved; {simulated:.0f} s simulated a run")
        print("| variant | median wall s | best wall s | x real time (median / best) "
              "| median CPU s (user+sys) |")
        print("|---|---|---|---|---|")
        medians = {}
        for key, label, _, _ in variants:
            walls = [w for w, _ in times[key]]
            cpus = [c for _, c in times[key]]
            medians[key] = (statistics.median(walls), statistics.median(cpus))
            print(f"| {label} | {medians[key][0]:.3f} | {min(walls):.3f} | "
                  f"{simulated / medians[key][0]:.0f}x / {simulated / min(walls):.0f}x | "
                  f"{medians[key][1]:.3f} |")
        csv_wall = medians["csv"][0] - medians["no_csv"][0]
        csv_cpu = medians["csv"][1] - medians["no_csv"][1]
        print(f"the CSVs' cost (CSV on - --no-csv, medians): {csv_wall * 1e3:.0f} ms wall "
              f"({100 * csv_wall / medians['csv'][0]:.0f} % of the run), "
              f"{csv_cpu * 1e3:.0f} ms CPU")
        if args.before:
            print("--before: same metrics.json bytes and the same doubles in every CSV")
        print(f"load average before {load_before[0]:.2f} {load_before[1]:.2f} "
              f"{load_before[2]:.2f}, after {load_after[0]:.2f} {load_after[1]:.2f} "
              f"{load_after[2]:.2f}; {os.cpu_count()} CPUs")
    finally:
        shutil.rmtree(scratch)


if __name__ == "__main__":
    main()
