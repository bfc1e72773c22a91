#!/usr/bin/env python3
"""Monitoring readers joining a real-time run (issue 13: "a monitoring reader
or tool that joins never stalls a control thread").

For each composition, the real-time sine runs (dsftsc_feso, pid fallback, as
the fault matrix runs it); past cycle 1500 a watcher (fault_probe) reads it
for a window, then READERS more fault_probe subscribers join at once (each a
new participant reading RigState, SupervisorStatus, DriveCommand, the
estimate and every output) and the watcher reads a second window of the same
length, and a third with the readers still reading (the join's cost or every
cycle's). Per window, from the RigStates the watcher received: how far the rig's
cycle advanced against the wall clock (1000 cycles a second when nothing
stalls it), the rig's own count of late commands (RigState.deadline_misses),
the worst release-to-command latency it reported, and the supervisor's state
at the end of the window; then what the path logged in the windows
(switches, FAULTs, the drive's latched stops). The watcher runs at the
shipped watcher_priority (SCHED_FIFO 10): on the normal scheduler it is
starved by the readers, and its receipt times then measure it, not the rig.

  python3 bench/faults/readers_join.py [--readers N] [--window S] [--runs N]
      [--build DIR] [--composition processes|node|both] [--reader-fifo PRIO]
      [--watcher-fifo PRIO] [--reader-transport shm|udp|system] [--system FILE]

A benchmark, not a test: the figures are this machine's. Only processes it
started are ended, by PID.
"""
import argparse
import os
import signal
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
EXPERIMENT = os.path.join(ROOT, "tests", "servoctl", "configs", "sine_long.yaml")
PROCESS_SYSTEM = os.path.join(ROOT, "tests", "faults", "configs", "realtime.yaml")
NODE_SYSTEM = os.path.join(ROOT, "config", "system", "sim_node_realtime.yaml")
RUNNING = 2
STATES = {0: "IDLE", 1: "ARMED", 2: "RUNNING", 3: "FAULT"}


def read_rows(path):
    rows = {"R": [], "S": []}
    try:
        with open(path) as f:
            for line in f:
                if not line.endswith("\n"):
                    break
                fields = line.rstrip("\n").split(",")
                if fields[0] in rows:
                    rows[fields[0]].append(fields)
    except FileNotFoundError:
        pass
    return rows


class Run:
    def __init__(self, composition, build, watcher_fifo, system=None):
        self.composition = composition
        self.watcher_fifo = watcher_fifo
        self.bin = os.path.join(build, "bin")
        self.scratch = tempfile.mkdtemp(prefix=f"servo-readers-join-{composition}.")
        self.system = system or (NODE_SYSTEM if composition == "node" else PROCESS_SYSTEM)
        self.watcher_csv = os.path.join(self.scratch, "watcher.csv")
        self.procs = []

    def start(self, name, argv):
        log = open(os.path.join(self.scratch, name.replace("/", "_") + ".log"), "w")
        self.procs.append(subprocess.Popen(argv, stdout=log, stderr=subprocess.STDOUT, cwd=ROOT))

    def service(self, name, program, *extra):
        self.start(name, [os.path.join(self.bin, program), "--system", self.system,
                          "--experiment", EXPERIMENT, *extra])

    def probe(self, name, csv, fifo=0, transport="system"):
        # fifo > 0: the probe under SCHED_FIFO at that priority (chrt), as a
        # tool that is given a watcher's priority. transport (fault_probe's
        # --transport): "system" the system file's profile, as servo-recorder;
        # "shm" the default profile with shared memory, whatever the system
        # runs on; "udp" the operator tools' profile (servoctl's).
        prefix = ["chrt", "-f", str(fifo)] if fifo > 0 else []
        self.start(name, prefix + [os.path.join(self.bin, "fault_probe"), self.system, csv,
                                   "--transport", transport])

    def start_system(self):
        # The order of the fault matrix: listeners first, the rig (or the
        # node, whose clock is its own) last.
        self.probe("watcher", self.watcher_csv, self.watcher_fifo)
        if self.composition == "node":
            self.service("node", "servo-node", "--id", "dsftsc_feso")
            return
        self.service("supervisor", "servo-supervisor", "--id", "dsftsc_feso")
        self.service("observer", "servo-observer")
        self.service("controller_dsftsc_feso", "servo-controller", "--id", "dsftsc_feso")
        self.service("controller_pid", "servo-controller", "--id", "pid")
        self.service("rig", "servo-rig-sim")

    def wait_running(self, seconds=90):
        end = time.time() + seconds
        while time.time() < end:
            for p in self.procs:
                if p.poll() is not None:
                    raise RuntimeError(f"{p.args[0]} exited {p.returncode} before RUNNING "
                                       f"(logs in {self.scratch})")
            if any(int(s[3]) == RUNNING and int(s[2]) >= 1500
                   for s in read_rows(self.watcher_csv)["S"]):
                return
            time.sleep(0.1)
        raise RuntimeError(f"not RUNNING past cycle 1500 within {seconds} s ({self.scratch})")

    def events(self, until_ns):
        """What the path logged before until_ns (not the shutdown's): the
        supervisor's switches and FAULTs, the drive's latched stops (a stall
        the rig's rate can hide)."""
        found = []
        for name in ("supervisor", "rig", "node"):
            try:
                with open(os.path.join(self.scratch, name + ".log")) as f:
                    for line in f:
                        if "switch at cycle" not in line and "FAULT at cycle" not in line and \
                                "safe stop latched" not in line:
                            continue
                        # spdlog's "[YYYY-mm-dd HH:MM:SS.mmm]", local time.
                        stamp = line[1:24]
                        at = time.mktime(time.strptime(stamp[:19], "%Y-%m-%d %H:%M:%S"))
                        if (at + float(stamp[19:])) * 1e9 < until_ns:
                            found.append(line.split("] ", 2)[-1].strip())
            except FileNotFoundError:
                pass
        return found

    def stop(self):
        for p in reversed(self.procs):
            if p.poll() is None:
                p.send_signal(signal.SIGTERM)
        for p in self.procs:
            try:
                p.wait(timeout=20)
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait()


def window(rows, begin_ns, end_ns):
    r = [x for x in rows["R"] if begin_ns <= int(x[1]) < end_ns]
    s = [x for x in rows["S"] if begin_ns <= int(x[1]) < end_ns]
    if len(r) < 2:
        return None
    wall = (int(r[-1][1]) - int(r[0][1])) / 1e9
    return {
        "cycles": f"{r[0][2]}-{r[-1][2]}",
        "rate": (int(r[-1][2]) - int(r[0][2])) / wall,
        "seen": len(r),
        "misses": int(r[-1][7]) - int(r[0][7]),
        "worst_latency": max(float(x[8]) for x in r),
        "state": STATES.get(int(s[-1][3]), "?") if s else "?",
    }


def measure(composition, readers, seconds, build, reader_fifo, reader_transport, watcher_fifo,
            system):
    run = Run(composition, build, watcher_fifo, system)
    run.start_system()
    try:
        run.wait_running()
        before = time.time_ns()
        time.sleep(seconds)
        joined = time.time_ns()
        for i in range(readers):
            run.probe(f"reader{i}", os.path.join(run.scratch, f"reader{i}.csv"), reader_fifo,
                      reader_transport)
        time.sleep(seconds)
        after = time.time_ns()
        # The readers stay: is their cost the join's, or every cycle's?
        time.sleep(seconds)
        settled = time.time_ns()
        rows = read_rows(run.watcher_csv)
        return (window(rows, before, joined), window(rows, joined, after),
                window(rows, after, settled), run.events(settled))
    finally:
        run.stop()


def row(composition, what, w, seconds):
    name = "servo-node" if composition == "node" else "processes"
    if w is None:
        return f"| {name} | {what} | the watcher received no RigState | | | | |"
    return (f"| {name} | {what} | {w['cycles']} | {w['rate']:.0f} | {w['misses']} | "
            f"{w['worst_latency']:.0f} | {w['state']} |")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--readers", type=int, default=10)
    parser.add_argument("--window", type=float, default=4.0, help="seconds a window")
    parser.add_argument("--runs", type=int, default=2)
    parser.add_argument("--build", default=os.path.join(ROOT, "build"))
    parser.add_argument("--composition", choices=["processes", "node", "both"], default="both")
    parser.add_argument("--reader-fifo", type=int, default=0,
                        help="SCHED_FIFO priority of the joining readers (0: normal scheduler)")
    parser.add_argument("--watcher-fifo", type=int, default=10,
                        help="SCHED_FIFO priority of the watcher that measures (the shipped "
                        "watcher_priority; 0: normal scheduler, starved as the readers are)")
    parser.add_argument("--system", help="the system file (default: the fault matrix's "
                        "real-time one, or sim_node_realtime for the node)")
    parser.add_argument("--reader-transport", choices=["shm", "udp", "system"], default="shm",
                        help="the joining readers' profile: the default one with shared "
                        "memory (shm), the operator tools' (udp: UDPv4 on loopback), or the "
                        "system file's (system)")
    args = parser.parse_args()
    if not os.access(os.path.join(args.build, "bin", "fault_probe"), os.X_OK):
        sys.exit(f"no {args.build}/bin/fault_probe: build first")
    os.environ.setdefault("SERVO_DDS_DOMAIN", "225")
    compositions = ["processes", "node"] if args.composition == "both" else [args.composition]
    scheduler = f"SCHED_FIFO {args.reader_fifo}" if args.reader_fifo > 0 else "normal scheduler"
    print(f"{args.readers} readers ({scheduler}, {args.reader_transport}) joining a real-time run, "
          f"{args.window:.0f} s windows, "
          f"{time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}, load average "
          f"{os.getloadavg()[0]:.2f}")
    print()
    print("| composition | window | cycles | rig cycles a second | rig deadline misses | "
          "worst latency (us) | supervisor at the end |")
    print("|---|---|---|---|---|---|---|")
    for n in range(args.runs):
        for composition in compositions:
            try:
                quiet, joining, joined, events = measure(composition, args.readers, args.window,
                                                 args.build, args.reader_fifo,
                                                 args.reader_transport, args.watcher_fifo,
                                                 args.system)
            except RuntimeError as e:
                print(f"| {composition} | run {n + 1} | {e} | | | | |", flush=True)
                continue
            print(row(composition, f"run {n + 1}, before", quiet, args.window))
            print(row(composition, f"run {n + 1}, {args.readers} readers joining", joining,
                      args.window))
            print(row(composition, f"run {n + 1}, the {args.readers} readers joined", joined,
                      args.window), flush=True)
            for event in events:
                print(f"| | run {n + 1}: {event} | | | | | |", flush=True)


if __name__ == "__main__":
    main()
