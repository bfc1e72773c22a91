"""What the checks of servo-can-bridge's candump -L logs share (check_candump.py,
check_release.py): the command line's log and node, the frames read with
python-can (Debian python3-can), a list of checks that prints each result,
and the CANopen fields of a frame."""
import argparse

import can

SYNC = 0x080


def arguments(description):
    """An argument parser with the log and --node; the caller adds its own."""
    parser = argparse.ArgumentParser(description=description)
    parser.add_argument("log")
    parser.add_argument("--node", type=int, default=1)
    return parser


def read_frames(path):
    return list(can.LogReader(path))


def word(frame, at=0):
    """The little-endian 16-bit word at byte `at` (controlword, statusword)."""
    return frame.data[at] | frame.data[at + 1] << 8


def is_nmt(frame, command, node):
    return frame.arbitration_id == 0 and bytes(frame.data) == bytes([command, node])


class Checks:
    """Prints 'ok   WHAT' or 'FAIL WHAT' for each check and keeps the failures."""

    def __init__(self):
        self.failures = []

    def __call__(self, ok, what):
        print(("ok   " if ok else "FAIL ") + what)
        if not ok:
            self.failures.append(what)

    def exit_status(self):
        return 1 if self.failures else 0
