#!/usr/bin/env python3
"""Reads servo-can-bridge's candump -L log with python-can (Debian python3-can)
and checks the CANopen conversation of one run:
  - NMT reset node, the boot-up, then NMT start of the node;
  - the SDO writes of the PDO map (0x1400/0x1600, 0x1800/0x1A00), each confirmed;
  - the CiA 402 enable sequence: controlword 0x06, 0x07, 0x0F, then the
    statusword 'operation enabled', all before any nonzero target torque;
  - exactly one SYNC a cycle, and the drive's TPDOs after each SYNC.
Exit status 0 when all hold; the failures are printed otherwise."""
import sys

from candump_checks import SYNC, Checks, arguments, is_nmt, read_frames, word


def main():
    ap = arguments("the CANopen conversation of one run")
    ap.add_argument("--cycles", type=int, required=True)
    ap.add_argument("--tpdos", type=int, default=3)
    a = ap.parse_args()
    node = a.node
    msgs = read_frames(a.log)
    check = Checks()

    check(len(msgs) > 0, f"{len(msgs)} frames read by python-can from {a.log}")
    ids = [m.arbitration_id for m in msgs]

    def first(pred, start=0):
        for i in range(start, len(msgs)):
            if pred(msgs[i]):
                return i
        return None

    reset = first(lambda m: is_nmt(m, 0x81, node))
    boot = first(lambda m: m.arbitration_id == 0x700 + node and bytes(m.data) == b"\x00",
                 reset or 0)
    start = first(lambda m: is_nmt(m, 0x01, node))
    check(reset is not None, "NMT reset node")
    check(boot is not None and reset is not None and boot > reset, "boot-up after the reset")
    check(start is not None and boot is not None and start > boot, "NMT start after the boot-up")

    # SDO downloads (ccs 1) to the PDO records, each answered 0x60 (not 0x80).
    writes, confirmed, aborted = {}, 0, 0
    for i, m in enumerate(msgs[: start or 0]):
        if m.arbitration_id == 0x600 + node and m.data[0] & 0xE0 == 0x20:
            index = m.data[1] | m.data[2] << 8
            writes.setdefault(index & 0xFF00, set()).add(index)
        if m.arbitration_id == 0x580 + node:
            confirmed += m.data[0] == 0x60
            aborted += m.data[0] == 0x80
    for base, name in ((0x1400, "RPDO communication"), (0x1600, "RPDO mapping"),
                       (0x1800, "TPDO communication"), (0x1A00, "TPDO mapping")):
        check(base in writes, f"SDO writes of the {name} records {sorted(hex(x) for x in writes.get(base, []))}")
    check(len(writes.get(0x1A00, [])) == a.tpdos, f"{a.tpdos} TPDO maps written")
    check(aborted == 0, f"no SDO abort ({confirmed} downloads confirmed)")

    # Enable sequence before torque.
    rpdo, tpdo1 = 0x200 + node, 0x180 + node
    controlwords, enabled_at, torque_at = [], None, None
    for i, m in enumerate(msgs):
        if m.arbitration_id == rpdo:
            cw = word(m)
            if not controlwords or controlwords[-1] != cw:
                controlwords.append(cw)
            target = int.from_bytes(bytes(m.data[2:4]), "little", signed=True)
            if target != 0 and torque_at is None:
                torque_at = i
        if m.arbitration_id == tpdo1 and enabled_at is None:
            sw = word(m)
            if sw & 0x6F == 0x27:
                enabled_at = i
    check(controlwords[:3] == [0x06, 0x07, 0x0F],
          "controlwords begin 0x06, 0x07, 0x0F: " + ", ".join(hex(c) for c in controlwords[:6]))
    check(enabled_at is not None, "statusword 'operation enabled'")
    check(torque_at is not None and enabled_at is not None and enabled_at < torque_at,
          "operation enabled before the first nonzero target torque")
    cw_0f = first(lambda m: m.arbitration_id == rpdo and m.data[0] == 0x0F)
    check(cw_0f is not None and enabled_at is not None and cw_0f < enabled_at,
          "0x0F sent before the drive reports operation enabled")

    # One SYNC a cycle; every SYNC followed by this node's TPDOs before the next.
    # The bridge's release after the last cycle (quick stop 0x0B while the
    # motor turns, shutdown 0x06, NMT enter pre-operational) sends SYNCs of
    # its own: the run's are those before its first RPDO.
    syncs = [i for i, x in enumerate(ids) if x == SYNC]
    pre_op = first(lambda m: is_nmt(m, 0x80, node))
    release = None
    if pre_op is not None:
        rpdos = [i for i in range(pre_op) if ids[i] == rpdo]
        enabled = [i for i in rpdos if msgs[i].data[0] == 0x0F]
        quick = [i for i in rpdos if msgs[i].data[0] == 0x0B and (not enabled or i > enabled[-1])]
        release = quick[0] if quick else (rpdos[-1] if rpdos else None)
    run_syncs = [i for i in syncs if release is None or i < release]
    check(len(run_syncs) == a.cycles,
          f"{len(run_syncs)} SYNCs for {a.cycles} cycles"
          + (f" (and {len(syncs) - len(run_syncs)} of the release)" if release else ""))
    tpdo_ids = {0x180 + node, 0x280 + node, 0x380 + node, 0x480 + node}
    incomplete = 0
    for k, s in enumerate(syncs):
        end = syncs[k + 1] if k + 1 < len(syncs) else len(ids)
        got = {x for x in ids[s + 1:end] if x in tpdo_ids}
        incomplete += len(got) != a.tpdos
    check(incomplete == 0, f"the {a.tpdos} TPDOs after every SYNC ({incomplete} cycles short)")
    print(f"{len(check.failures)} failures")
    return check.exit_status()


if __name__ == "__main__":
    sys.exit(main())
