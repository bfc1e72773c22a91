#!/usr/bin/env python3
"""Stands in for systemd's notify socket: every sd_notify message a program sends to
$NOTIFY_SOCKET, one line each, prefixed with its time (ms since the Unix epoch).

  notify_listener.py SOCKET_PATH OUT_FILE     (until SIGTERM)
"""
import signal
import socket
import sys
import time

path, out = sys.argv[1], sys.argv[2]
sock = socket.socket(socket.AF_UNIX, socket.SOCK_DGRAM)
sock.bind(path)
signal.signal(signal.SIGTERM, lambda *_: sys.exit(0))
with open(out, "w", buffering=1) as f:
    while True:
        data = sock.recv(65536).decode(errors="replace")
        for line in data.splitlines():
            f.write(f"{int(time.time() * 1000)} {line}\n")
