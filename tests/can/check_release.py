#!/usr/bin/env python3
"""Reads servo-can-bridge's candump -L log (python3-can) and checks how the
bridge ended a run with the motor turning (the default PDO map of
config/drives/sim_drive.yaml: RPDO1 controlword + target torque, TPDO1
statusword, TPDO2 position + velocity):
  - quick stop: controlword 0x0B after operation enabled, the motor turning;
  - from it on, no nonzero target torque;
  - SYNC each period until the statusword says switch on disabled, within
    the ramp's time at the deceleration plus half a second;
  - then shutdown (0x06), then NMT enter pre-operational (0x80) to the node.
Exit status 0 when all hold."""
import math
import struct
import sys

from candump_checks import SYNC, Checks, arguments, is_nmt, read_frames, word


def main():
    ap = arguments("how the bridge ended a run with the motor turning")
    ap.add_argument("--counts-per-rev", type=float, default=131072)
    ap.add_argument("--deceleration", type=float, required=True, help="rad/s² (0x6085)")
    ap.add_argument("--period", type=float, default=0.001)
    a = ap.parse_args()
    node = a.node
    msgs = read_frames(a.log)
    check = Checks()

    rpdo, tpdo1, tpdo2 = 0x200 + node, 0x180 + node, 0x280 + node
    quick_stop, speed, enabled_seen = None, None, False
    for i, m in enumerate(msgs):
        if m.arbitration_id == tpdo2 and len(m.data) == 8:
            speed = struct.unpack_from("<i", bytes(m.data), 4)[0] * 2 * math.pi / a.counts_per_rev
        if m.arbitration_id == rpdo:
            cw = word(m)
            enabled_seen |= cw == 0x0F
            if cw == 0x0B and enabled_seen:
                quick_stop = i
                break
    check(quick_stop is not None, "quick stop (controlword 0x0B) after operation enabled")
    if quick_stop is None:
        return 1
    check(speed is not None and abs(speed) > 0.5,
          f"the motor turning at the quick stop: {speed:.1f} rad/s")
    shutdown = pre_op = disabled = None
    syncs = 0
    torque_after = 0
    for i in range(quick_stop, len(msgs)):
        m = msgs[i]
        if m.arbitration_id == rpdo:
            cw = word(m)
            torque = struct.unpack_from("<h", bytes(m.data), 2)[0]
            torque_after += torque != 0
            if cw == 0x06 and shutdown is None:
                shutdown = i
            elif cw != 0x0B and shutdown is None:
                check(False, f"controlword 0x{cw:02X} between the quick stop and the shutdown")
        if m.arbitration_id == SYNC and shutdown is None:
            syncs += 1
        if m.arbitration_id == tpdo1 and disabled is None:
            sw = word(m)
            if sw & 0x4F == 0x40:
                disabled = i
        if is_nmt(m, 0x80, node) and pre_op is None:
            pre_op = i
    check(torque_after == 0, f"no nonzero target torque from the quick stop on ({torque_after})")
    check(disabled is not None and (shutdown is None or disabled < shutdown),
          "the statusword switch on disabled before the shutdown")
    check(shutdown is not None, "shutdown (0x06) after the quick stop")
    check(pre_op is not None and shutdown is not None and pre_op > shutdown,
          "NMT enter pre-operational to the node after the shutdown")
    bound = abs(speed or 0) / a.deceleration / a.period + 0.5 / a.period + 2
    check(1 <= syncs <= bound, f"{syncs} SYNCs through the stop (bound {bound:.0f})")
    if shutdown is not None:
        dt = msgs[shutdown].timestamp - msgs[quick_stop].timestamp
        print(f"     quick stop to shutdown: {dt * 1e3:.0f} ms, from {speed:.1f} rad/s")
    return check.exit_status()


if __name__ == "__main__":
    sys.exit(main())
