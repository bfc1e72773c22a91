#!/usr/bin/env python3
"""One case of the fault matrix: start the system service by service (as the
units do), let the sine run, SIGKILL or freeze one process, and check what the
survivors declare, how many periods it took, what current flowed and how fast
the motor went; then SIGTERM every survivor and check each exits 0.

    fault_case.py VICTIM MODE      VICTIM: observer supervisor rig active
                                   fallback recorder stop_supervisor stop_rig
                                   restart_active (SIGKILL, started again at once)
                                   readers (no fault: 10 servoctl echo readers join)
                                   MODE: realtime lockstep

Bounds come from the configuration (watchdog_periods, command_timeout_periods,
quick_stop_max_time_s), in cycles, never from wall-clock time; the waits are
bounded in time only so that a hung case ends. SERVO_FAULT_RESULTS, if set,
names a JSON-lines file the case appends its outcome to (the tables of
docs/operating.md, "The fault matrix").
"""
import json
import math
import os
import re
import signal
import subprocess
import sys
import tempfile
import time

BIN = os.environ["SERVO_BIN"]
SOURCE = os.environ["SERVO_SOURCE"]
PROBE = os.environ["FAULT_PROBE"]
HERE = os.path.join(SOURCE, "tests", "faults")
EXPERIMENT = os.path.join(SOURCE, "tests", "servoctl", "configs", "sine_long.yaml")

IDLE, ARMED, RUNNING, FAULT = 0, 1, 2, 3
SPEED_LIMIT = 3000 * 2 * math.pi / 60  # rad/s, the experiment's speed_limit_rpm
HARD_SPEED = 1.1 * SPEED_LIMIT


# The case under way: a failure shows its processes' last log lines.
CURRENT = None


def fail(message):
    print(f"FAIL: {message}", file=sys.stderr)
    if CURRENT is not None:
        CURRENT.dump()
    sys.exit(1)


def yaml_value(path, key):
    """A top-level scalar of one of our flat config files."""
    with open(path) as f:
        for line in f:
            line = line.split("#", 1)[0].strip()
            if line.startswith(key + ":"):
                return float(line.split(":", 1)[1])
    raise KeyError(f"{path}: {key}")


def system_entry(path, service):
    """The config file a system file names for `service` (under services:)."""
    with open(path) as f:
        for line in f:
            line = line.split("#", 1)[0]
            if line.startswith("  ") and line.strip().startswith(service + ":"):
                return line.split(":", 1)[1].strip()
    raise KeyError(f"{path}: services.{service}")


class Case:
    def __init__(self, victim, mode):
        self.victim, self.mode = victim, mode
        self.system = os.path.join(HERE, "configs", f"{mode}.yaml")
        here = os.path.dirname(self.system)
        sup = os.path.join(here, system_entry(self.system, "supervisor"))
        rig = os.path.join(here, system_entry(self.system, "rig"))
        self.watchdog = int(yaml_value(sup, "watchdog_periods"))
        self.hold = int(yaml_value(sup, "hold_last_current_periods"))
        self.command_timeout = int(yaml_value(rig, "command_timeout_periods"))
        self.stop_periods = int(round(yaml_value(rig, "quick_stop_max_time_s") / 0.001))
        self.scratch = tempfile.mkdtemp(prefix=f"servo-fault-{victim}-{mode}.")
        self.csv = os.path.join(self.scratch, "probe.csv")
        self.mark = os.path.join(self.scratch, "started")
        open(self.mark, "w").close()
        self.procs = {}  # name -> Popen, only what this case started
        self.injected_at = None  # the supervisor's last cycle at the injection

    def start(self, name, argv):
        log = open(os.path.join(self.scratch, name.replace("/", "_") + ".log"), "w")
        self.procs[name] = subprocess.Popen(argv, stdout=log, stderr=subprocess.STDOUT, cwd=SOURCE)

    def service(self, name, program, *extra):
        self.start(name, [os.path.join(BIN, program), "--system", self.system,
                          "--experiment", EXPERIMENT, *extra])

    def start_system(self):
        probe = [PROBE, self.system, self.csv]
        if self.mode == "realtime":
            # As servo-recorder reads, at watcher_priority: on a system with
            # shared memory a reader on the normal scheduler can hold the
            # control threads' writes to its port (docs/benchmarks.md,
            # "Readers joining a real-time run").
            probe = ["chrt", "-f", str(int(yaml_value(self.system, "watcher_priority")))] + probe
        self.start("probe", probe)
        self.service("supervisor", "servo-supervisor", "--id", "dsftsc_feso")
        self.service("observer", "servo-observer")
        self.service("controller/dsftsc_feso", "servo-controller", "--id", "dsftsc_feso")
        self.service("controller/pid", "servo-controller", "--id", "pid")
        self.service("recorder", "servo-recorder", "--out", os.path.join(self.scratch, "trace.mcap"))
        self.service("rig", "servo-rig-sim")

    def read(self):
        rows = {"R": [], "S": [], "C": [], "E": [], "O": []}
        try:
            with open(self.csv) as f:
                for line in f:
                    # The probe may be writing the last line: only whole ones.
                    if not line.endswith("\n"):
                        break
                    fields = line.rstrip("\n").split(",")
                    if fields[0] in rows and len(fields) >= 3:
                        rows[fields[0]].append(fields)
        except FileNotFoundError:
            pass
        return rows

    def wait_until(self, predicate, seconds, what):
        deadline = time.monotonic() + seconds
        while time.monotonic() < deadline:
            rows = self.read()
            if predicate(rows):
                return rows
            for name, p in self.procs.items():
                if p.poll() is not None and name != self.victim_name():
                    fail(f"{name} exited with {p.returncode} while waiting for {what}")
            time.sleep(0.1)
        fail(f"no {what} within {seconds} s")

    def victim_name(self):
        return {"active": "controller/dsftsc_feso", "restart_active": "controller/dsftsc_feso",
                "fallback": "controller/pid",
                "stop_supervisor": "supervisor", "stop_rig": "rig"}.get(self.victim, self.victim)

    def transport_stall(self):
        """(ms, cycle) of the longest gap between two statuses after the
        injection when longer than STALL_MS, else None."""
        statuses = [x for x in self.read()["S"] if self.injected_at is not None
                    and int(x[2]) >= self.injected_at]
        worst = max(status_gaps(statuses), default=None)
        return worst[:2] if worst and worst[0] > STALL_MS else None

    def dump(self):
        for name in self.procs:
            path = os.path.join(self.scratch, name.replace("/", "_") + ".log")
            with open(path) as f:
                lines = f.readlines()
            print(f"--- {name} (last lines)", file=sys.stderr)
            sys.stderr.writelines(lines[-15:])
        # Where the run stalled (a lockstep timeout is wall-clock), and where
        # it faulted, as the probe saw the supervisor.
        statuses = self.read()["S"]
        gaps = sorted(status_gaps(statuses))[-5:]
        print("--- longest gaps between statuses (ms, cycle, next cycle): "
              + ", ".join(f"{g:.0f} {c} {n}" for g, c, n in reversed(gaps)), file=sys.stderr)
        fault = first(statuses, lambda s: int(s[3]) == FAULT)
        if fault:
            print(f"--- first FAULT status: {fault}", file=sys.stderr)
        stall = None if self.victim.startswith("stop_") else self.transport_stall()
        if stall:
            print(f"--- the survivors stalled {stall[0]:.0f} ms at cycle {stall[1]} after the "
                  f"injection (over {STALL_MS} ms: the transport, not a configured wait)",
                  file=sys.stderr)

    def stop_survivors(self, names=None):
        """SIGTERM every process still alive (of NAMES, when given); each must
        exit 0 within 20 s."""
        survivors = {n: p for n, p in self.procs.items()
                     if p.poll() is None and (names is None or n in names)}
        for p in survivors.values():
            p.send_signal(signal.SIGTERM)
        bad = []
        for name, p in survivors.items():
            try:
                rc = p.wait(timeout=20)
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait()
                bad.append(f"{name} hung after SIGTERM")
                continue
            if rc != 0 and name != "probe":
                bad.append(f"{name} exited {rc} on SIGTERM")
        return [n for n in survivors if n != "probe"], bad


def rejoin(case, column, what):
    """Restarts the victim; the supervisor must take it back (the flag in
    SupervisorStatus column `column` true again), within 30 s."""
    name = case.victim_name()
    program = "servo-observer" if name == "observer" else "servo-controller"
    extra = [] if name == "observer" else ["--id", name.split("/")[1]]
    since = max(int(s[2]) for s in case.read()["S"])
    case.service(name, program, *extra)
    rows = case.wait_until(
        lambda r: any(int(s[column]) == 1 and int(s[2]) > since for s in r["S"]), 30,
        f"{what} again after the restart")
    back = first(rows["S"], lambda s: int(s[column]) == 1 and int(s[2]) > since)
    return f"; restarted, {what} again at cycle {back[2]}"


READERS = 10


def join_readers(case):
    """READERS `servoctl echo servo/rig/state` at once, each a new participant
    on the operator tools' profile (UDPv4 on loopback), as people watching a
    run start them; each must receive, then they read 2 s more and are
    stopped (exit 0). Issue 13: a reader that joins never stalls a control
    thread."""
    # Each reader's samples go to its log (start() sends stdout there).
    outs = [os.path.join(case.scratch, f"reader{i}.log") for i in range(READERS)]
    for i in range(READERS):
        case.start(f"reader{i}", [os.path.join(BIN, "servoctl"), "--system", case.system,
                                  "--discovery-timeout", "15", "echo", "servo/rig/state"])

    def received():
        got = 0
        for o in outs:
            with open(o) as f:
                got += any(line.startswith("cycle=") for line in f)
        return got

    deadline = time.monotonic() + 30
    while received() < READERS:
        if time.monotonic() > deadline:
            fail(f"not every reader received within 30 s: {received()} of {READERS}")
        time.sleep(0.1)
    time.sleep(2.0)
    names = [f"reader{i}" for i in range(READERS)]
    # stop_survivors passes over the dead: a reader gone by itself must have
    # exited 0, as one stopped must.
    bad = [f"{n} exited {case.procs[n].returncode} by itself" for n in names
           if case.procs[n].poll() not in (None, 0)]
    bad += case.stop_survivors(names)[1]
    if bad:
        fail("; ".join(bad))
    for name in names:
        del case.procs[name]
    return f"{READERS} servoctl echo readers joined, read 2 s, stopped"


def logged_events(case):
    """The path's switches, FAULTs and the drive's latched stops, as logged."""
    found = []
    for name in ("supervisor", "rig"):
        with open(os.path.join(case.scratch, name + ".log")) as f:
            found += [line.strip() for line in f if "switch at cycle" in line
                      or "FAULT at cycle" in line or "safe stop latched" in line]
    return found


def unchanged_after(case, last, what):
    """The statuses after cycle LAST, read now: at least 100, every one
    RUNNING on dsftsc_feso (WHAT changed nothing)."""
    rows = case.read()
    after = [s for s in rows["S"] if int(s[2]) > last]
    if len(after) < 100:
        fail(f"only {len(after)} statuses after {what}")
    changed = [s for s in after if int(s[3]) != RUNNING or s[4] != "dsftsc_feso"]
    if changed:
        fail(f"{what} changed the state or the controller: {changed[0]}")
    return rows


def switch_cause(case):
    """The cause the supervisor logged for its first switch ("switch at
    cycle K: A -> B (CAUSE)")."""
    with open(os.path.join(case.scratch, "supervisor.log")) as f:
        for line in f:
            if "switch at cycle" in line:
                return line.rstrip().rsplit("(", 1)[1].rstrip(")")
    fail("the supervisor logged no switch")


def last_received(case, name, pattern):
    """Lockstep: the last cycle a survivor received of a dead writer's topic,
    from the first line of its log saying cycle K was missing (PATTERN's
    group), else None."""
    with open(os.path.join(case.scratch, name.replace("/", "_") + ".log")) as f:
        for line in f:
            found = re.search(pattern, line)
            if found:
                return int(found.group(1)) - 1
    return None


def count_from_survivor(case, last, name, pattern, what):
    """The probe can lose a killed writer's last samples for good (no
    retransmission from the dead): in a CI run it saw commands up to 1490
    while the rig had received 1541, 71 periods before the latch instead of
    20. In lockstep a survivor's log says what it received."""
    if case.mode != "lockstep":
        return last
    received = last_received(case, name, pattern)
    if received is not None and received > last:
        print(f"the probe saw {what} up to cycle {last}, {name} received {received}")
        return received
    return last


def status_gaps(statuses):
    """(ms, cycle, next cycle) between each two consecutive SupervisorStatus rows."""
    return [((int(b[1]) - int(a[1])) / 1e6, int(a[2]), int(b[2]))
            for a, b in zip(statuses, statuses[1:])]


def first(rows, predicate):
    for r in rows:
        if predicate(r):
            return r
    return None


def check_shared_memory(case):
    """No Fast DDS segment of this case left behind: the victim's are removed
    by the next participant that starts (every process cleans stale ones),
    here a probe; then nothing changed since the case began may remain.
    Every process of the case has stopped: first the victims' files ripen
    (the cleaner, like the check, leaves files younger than 2 s alone; a
    probe right after the stop left them, and the check 1 s later named them)."""
    time.sleep(2.5)
    probe = subprocess.Popen([PROBE, case.system, os.path.join(case.scratch, "after.csv")],
                             stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, cwd=SOURCE,
                             env=dict(os.environ, FAULT_PROBE_CLEAN_SHM="1"))
    time.sleep(1.0)
    probe.terminate()
    probe.wait(timeout=20)
    result = subprocess.run(
        ["bash", os.path.join(SOURCE, "tests", "shm", "no_leftover_segments.sh"), "--since",
         case.mark, "--domain", os.environ["SERVO_DDS_DOMAIN"]],
        capture_output=True, text=True, timeout=60)
    if result.returncode == 0:
        print(result.stdout.strip())
        return
    # A port no process holds a lock on, with no lock file at all, cannot be
    # told from a live one as root here (PID 1's maps are unreadable), so no
    # cleaner removes it (tests/shm, docs/design.md); anything else is a leak.
    listing = (result.stdout + result.stderr).splitlines()
    names = [line.split()[0] for line in listing if line.startswith("  fastrtps_")]
    leaks = [n for n in names if not (n.startswith("fastrtps_port") and not any(
        os.path.exists(f"/dev/shm/{n}{suffix}") for suffix in ("_el", "_sl")))]
    if leaks or not names:
        fail(f"shared memory left behind: {result.stdout.strip()} {result.stderr.strip()}")
    print(f"no leftover data segment or locked port; {len(names)} lockless port(s) of the domain "
          "left (not removable as root here)")


# Each case runs once: a second try that passes would hide what made the first
# fail. The rerun this replaced was for Fast DDS 2.9's shared-memory port lock:
# a victim SIGKILLed holding it stalled every survivor's write 1 s a try (its
# interprocess lock timeout), 1.0-3.1 s between statuses in 1 of 12-14 kills,
# which lockstep's waits declare a loss. Both systems of the matrix now run on
# UDPv4 alone (configs/*.yaml: servo_loopback_udp), where no port is shared. A
# failure still names such a stall: statuses further apart than STALL_MS after
# the injection (the configured waits never part two by more than 0.45 s).
STALL_MS = 900


def main():
    global CURRENT
    victim, mode = sys.argv[1], sys.argv[2]
    case = CURRENT = Case(victim, mode)
    N, T, Q = case.watchdog, case.command_timeout, case.stop_periods
    case.start_system()
    try:
        run(case, N, T, Q)
    finally:
        # Whatever is left after a failure: SIGTERM, then SIGKILL.
        left = [p for p in case.procs.values() if p.poll() is None]
        for p in left:
            try:
                os.kill(p.pid, signal.SIGCONT)
                p.terminate()
            except ProcessLookupError:
                pass
        for p in left:
            try:
                p.wait(timeout=20)
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait()
    check_shared_memory(case)
    print("PASS")


def run(case, N, T, Q):
    victim, mode = case.victim, case.mode
    case.wait_until(
        lambda r: any(int(s[3]) == RUNNING and int(s[2]) >= 1500 for s in r["S"]), 90,
        "RUNNING past cycle 1500")
    name = case.victim_name()
    proc = case.procs.get(name)
    case.injected_at = max(int(s[2]) for s in case.read()["S"])
    if victim == "readers":
        injected = case.read()
        action = join_readers(case)
    elif victim.startswith("stop_"):
        proc.send_signal(signal.SIGSTOP)
        time.sleep(2.0)
        injected = case.read()
        proc.send_signal(signal.SIGCONT)
        action = "SIGSTOP 2 s"
    else:
        proc.kill()
        proc.wait()
        injected = case.read()
        if victim == "restart_active":
            # As systemd's Restart= does, only sooner: back within the
            # watchdog's periods, with a state begun anew.
            case.service(name, "servo-controller", "--id", "dsftsc_feso")
        action = action_of(victim)
    print(f"{action} {name} ({mode})")

    # What the victim last did, as the probe saw it.
    def last_cycle(rows, kind, cond=lambda r: True):
        c = [int(r[2]) for r in rows[kind] if cond(r)]
        return max(c) if c else None

    # A killed victim's newest sample before the outcome at cycle `at`, read
    # after it: the probe, a plain subscriber, can lag behind the kill by
    # hundreds of cycles on a loaded machine (real time), so the periods are
    # counted from what the victim really sent last, not from what had
    # arrived then. A frozen one sends again after SIGCONT: what had arrived
    # after its 2 s freeze is what it sent.
    def last_before(at, kind, cond=lambda r: True, seen=None):
        if victim.startswith("stop_"):
            return seen
        newest = last_cycle(case.read(), kind, lambda r: cond(r) and int(r[2]) < at)
        return newest if newest is not None else seen

    outcome, periods, bound = "", None, None
    if victim in ("observer",):
        last = last_cycle(injected, "E")
        rows = case.wait_until(lambda r: any(s[4] == "pid" and int(s[2]) > last for s in r["S"]), 30,
                               "switch to pid")
        sw = first(rows["S"], lambda s: s[4] == "pid" and int(s[2]) > last)
        last = last_before(int(sw[2]), "E", seen=last)
        last = count_from_survivor(case, last, "controller/pid",
                                   r"DisturbanceEstimate of cycle (\d+) missing", "estimates")
        # Fresh means of k or k - 1: the loss shows one cycle later.
        periods, bound = int(sw[2]) - last, N + 3
        time.sleep(1.0)
        rows = case.read()
        end = rows["S"][-1]
        if int(end[3]) != RUNNING or end[4] != "pid":
            fail(f"not RUNNING on pid at the end: {end}")
        if int(end[6]) != 0:
            fail("observer_available still true")
        outcome = "switch to pid (observer lost), RUNNING"
        outcome += rejoin(case, 6, "observer_available")
    elif victim in ("active", "restart_active", "fallback"):
        vid = "pid" if victim == "fallback" else "dsftsc_feso"
        last = last_cycle(injected, "O", lambda o: o[3] == vid)
        if victim != "fallback":
            rows = case.wait_until(lambda r: any(s[4] == "pid" and int(s[2]) > last for s in r["S"]),
                                   30, "switch to pid")
            sw = first(rows["S"], lambda s: s[4] == "pid" and int(s[2]) > last)
            cause = switch_cause(case)
            outcome = f"switch to pid ({cause}), RUNNING"
            if victim == "active" and cause != "watchdog fallback":
                fail(f"switch cause {cause!r}, not the watchdog's")
            if victim == "active":
                # The dead controller's last current is held for the hold's
                # periods only, then 0 A until the fallback drives (2 cycles
                # of margin for outputs the probe lost before the kill).
                dead = last_before(int(sw[2]), "O", lambda o: o[3] == vid, seen=last)
                held = [c for c in case.read()["C"]
                        if dead + case.hold + 2 < int(c[2]) <= int(sw[2]) and float(c[3]) != 0.0]
                if held:
                    fail(f"current after the {case.hold}-period hold: cycle {held[0][2]} "
                         f"{float(held[0][3]):.3f} A (the victim's last output {dead})")
                outcome += f"; 0 A from {case.hold} periods after its last output"
            # Back before the watchdog's N periods or not, the restarted one
            # never drives on: it is a shadow, its outputs taken again.
            if victim == "restart_active":
                if cause not in ("controller restarted", "watchdog fallback"):
                    fail(f"switch cause {cause!r}")
                rows = case.wait_until(
                    lambda r: any(o[3] == vid and int(o[2]) > int(sw[2]) for o in r["O"]), 30,
                    "the restarted controller's outputs")
                back = first(rows["O"], lambda o: o[3] == vid and int(o[2]) > int(sw[2]))
                outcome += f"; its outputs again from cycle {back[2]}, a shadow"
        else:
            rows = case.wait_until(
                lambda r: any(int(s[5]) == 0 and int(s[2]) > last for s in r["S"]), 30,
                "fallback_available false")
            sw = first(rows["S"], lambda s: int(s[5]) == 0 and int(s[2]) > last)
            outcome = "fallback_available false, dsftsc_feso RUNNING"
            outcome += rejoin(case, 5, "fallback_available")
        last = last_before(int(sw[2]), "O", lambda o: o[3] == vid, seen=last)
        periods, bound = int(sw[2]) - last, N + 2
        time.sleep(1.0)
        end = case.read()["S"][-1]
        want = "dsftsc_feso" if victim == "fallback" else "pid"
        if int(end[3]) != RUNNING or end[4] != want:
            fail(f"not RUNNING on {want} at the end: {end}")
    elif victim == "recorder":
        last = last_cycle(injected, "S")
        time.sleep(2.0)
        unchanged_after(case, last, "the recorder's death")
        outcome, periods, bound = "no effect, RUNNING", 0, 0
    elif victim == "readers":
        # A control thread held for the watchdog's periods would show as a
        # switch or a FAULT (the supervisor's own cycle gap, a lost rig, a
        # lost controller or observer), a drive's stop as its latch.
        last = last_cycle(injected, "S")
        rows = unchanged_after(case, last, "the readers' join")
        logged = logged_events(case)
        if logged:
            fail(f"the path logged while the readers joined: {logged[0]}")
        r = [x for x in rows["R"] if int(x[2]) > last]
        late = int(r[-1][7]) - int(r[0][7]) if len(r) > 1 else 0
        outcome, periods, bound = (f"no effect, RUNNING ({late} late commands in cycles "
                                   f"{r[0][2] if r else '-'}-{r[-1][2] if r else '-'})"), 0, 0
    elif victim in ("supervisor", "stop_supervisor"):
        last = last_cycle(injected, "C")
        rows = case.wait_until(
            lambda r: any(int(x[5]) == 1 and int(x[2]) > last for x in r["R"]), 30,
            "the rig's safe stop")
        latch = first(rows["R"], lambda x: int(x[5]) == 1 and int(x[2]) > last)
        if "commands lost" not in latch[6]:
            fail(f"safe stop reason: {latch[6]}")
        last = last_before(int(latch[2]), "C", seen=last)
        if victim == "supervisor":
            last = count_from_survivor(case, last, "rig", r"no DriveCommand for cycle (\d+) within",
                                       "commands")
        periods, bound = int(latch[2]) - last, T + 2
        rows = case.wait_until(
            lambda r: any(int(x[2]) > int(latch[2]) + Q + 2 for x in r["R"]), 30,
            "the end of the quick stop's time bound")
        late = [x for x in rows["R"] if int(x[2]) > int(latch[2]) + Q + 1]
        if any(float(x[4]) != 0.0 for x in late):
            fail("current after the quick stop's bound")
        if any(int(x[5]) != 1 for x in late):
            fail("the safe stop released by itself")
        outcome = f"rig quick stop, latched ({latch[6]})"
        if victim == "stop_supervisor":
            # Back from the freeze, the supervisor must not command again.
            rows = case.wait_until(
                lambda r: any(int(s[3]) == FAULT for s in r["S"] if int(s[2]) > last), 30,
                "the supervisor's FAULT after the freeze")
            fault = first(rows["S"], lambda s: int(s[3]) == FAULT and int(s[2]) > last)
            time.sleep(1.0)
            rows = case.read()
            if any(int(c[4]) == 1 for c in rows["C"] if int(c[2]) > int(fault[2])):
                fail("the supervisor enabled the drive after its freeze")
            outcome += f"; supervisor FAULT ({fault[9]})"
    elif victim in ("rig", "stop_rig"):
        last = last_cycle(injected, "R")
        rows = case.wait_until(lambda r: any(int(s[3]) == FAULT for s in r["S"]), 30,
                               "the supervisor's FAULT")
        fault = first(rows["S"], lambda s: int(s[3]) == FAULT)
        if "rig" not in fault[9]:
            fail(f"fault reason: {fault[9]}")
        last = last_before(int(fault[2]), "R", seen=last)
        periods, bound = int(fault[2]) - last, N + 2
        time.sleep(1.0)
        rows = case.read()
        if any(int(c[4]) == 1 for c in rows["C"] if int(c[2]) > int(fault[2])):
            fail("the drive was enabled after the FAULT")
        if victim == "stop_rig":
            late = [x for x in rows["R"] if int(x[2]) > last + T + Q + 2]
            if any(float(x[4]) != 0.0 for x in late):
                fail("current after the rig came back from its freeze")
        outcome = f"supervisor FAULT ({fault[9]})"
    else:
        fail(f"unknown victim {victim}")

    rows = case.read()
    top = max((abs(float(x[3])) for x in rows["R"]), default=0.0)
    if top > HARD_SPEED:
        fail(f"motor speed {top:.1f} rad/s above 110 % of the limit ({HARD_SPEED:.1f})")
    if periods is not None and bound and periods > bound:
        fail(f"{periods} periods to the outcome, bound {bound}")
    survivors, bad = case.stop_survivors()
    if bad:
        fail("; ".join(bad))
    print(f"outcome: {outcome}")
    print(f"periods to it: {periods} (bound {bound}); max |motor speed| {top:.1f} rad/s "
          f"(110 % of the limit: {HARD_SPEED:.1f})")
    print(f"survivors exited 0 on SIGTERM: {', '.join(survivors)}")
    results = os.environ.get("SERVO_FAULT_RESULTS")
    if results:
        with open(results, "a") as f:
            f.write(json.dumps({"victim": victim, "mode": mode, "action": action_of(victim),
                                "outcome": outcome, "periods": periods, "bound": bound,
                                "max_speed_rad_s": round(top, 1)}) + "\n")


def action_of(victim):
    if victim == "readers":
        return f"{READERS} readers join"
    if victim == "restart_active":
        return "SIGKILL, started again at once"
    return "SIGSTOP 2 s" if victim.startswith("stop_") else "SIGKILL"


if __name__ == "__main__":
    main()
