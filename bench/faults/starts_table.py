"""Prints hundred_starts.sh's table from its results (run, status, exit, wall s, late
commands or -, why, the supervisor's first switch or nothing)."""
import statistics
import sys


def late_summary(lates):
    if not lates:
        return "-"
    return f"{statistics.median(lates):g}, {max(lates)} ({sum(1 for n in lates if n)})"


def main(results, system, experiment):
    rows = []
    lates = []  # the rig's late commands, in the runs that say
    switches = []  # (run, "switch at cycle K: A -> B (cause)")
    with open(results) as f:
        for line in f:
            run, status, code, wall, late, why, switch = (line.rstrip("\n").split("\t") +
                                                          ["", ""])[:7]
            rows.append((int(run), status, int(code), float(wall), why))
            if switch:
                switches.append((int(run), switch))
            if late != "-":
                lates.append(int(late))
    statuses = ("finished", "faulted", "failed", "slow", "deadlocked")
    count = {s: sum(1 for r in rows if r[1] == s) for s in statuses}
    walls = [r[3] for r in rows if r[1] in ("finished", "faulted")]
    print(f"Real-time starts: {system}, {experiment}")
    print("| runs | finished | of them with a FAULT | failed | slow (over the bound, all cycles "
          "done) | deadlocked | of them with a switch | median wall (s) | max wall (s) "
          "| late commands a run: median, max (runs with any) |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    median = f"{statistics.median(walls):.2f}" if walls else "-"
    longest = f"{max(walls):.2f}" if walls else "-"
    print(f"| {len(rows)} | {count['finished'] + count['faulted']} | {count['faulted']} "
          f"| {count['failed']} | {count['slow']} | {count['deadlocked']} | {len(switches)} "
          f"| {median} | {longest} | {late_summary(lates)} |")
    for run, switch in switches:
        print(f"run {run}: {switch}")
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
