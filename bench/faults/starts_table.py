"""Prints hundred_starts.sh's table from its results (run, status, exit, wall s, why)."""
import statistics
import sys


def main(results, system, experiment):
    rows = []
    with open(results) as f:
        for line in f:
            run, status, code, wall, why = (line.rstrip("\n").split("\t") + [""])[:5]
            rows.append((int(run), status, int(code), float(wall), why))
    statuses = ("finished", "faulted", "failed", "slow", "deadlocked")
    count = {s: sum(1 for r in rows if r[1] == s) for s in statuses}
    walls = [r[3] for r in rows if r[1] in ("finished", "faulted")]
    print(f"Real-time starts: {system}, {experiment}")
    print("| runs | finished | of them with a FAULT | failed | slow (over the bound, all cycles "
          "done) | deadlocked | median wall (s) | max wall (s) |")
    print("|---|---|---|---|---|---|---|---|")
    median = f"{statistics.median(walls):.2f}" if walls else "-"
    longest = f"{max(walls):.2f}" if walls else "-"
    print(f"| {len(rows)} | {count['finished'] + count['faulted']} | {count['faulted']} "
          f"| {count['failed']} | {count['slow']} | {count['deadlocked']} | {median} | {longest} |")
    reasons = {}
    for run, status, code, wall, why in rows:
        if status == "faulted":
            # "...: FAULT at cycle 19: watchdog: no sample ..." -> "watchdog", "19"
            after = why.split("FAULT at cycle ", 1)[-1]
            cycle, _, rest = after.partition(": ")
            reason = rest.split(":")[0] or "?"
            reasons.setdefault(reason, []).append(cycle)
        elif status != "finished":
            print(f"run {run}: {status}, exit {code}, {wall:.2f} s: {why or '(no message)'}")
    for reason, cycles in sorted(reasons.items(), key=lambda kv: -len(kv[1])):
        print(f"FAULT '{reason}' in {len(cycles)} run(s), at cycles {', '.join(cycles)}")
    return 0 if count["failed"] + count["deadlocked"] == 0 else 1


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:4]))
