# servo-foxglove (the live view for Foxglove: docs/live-view.md). Every key is optional; these are
# the defaults, except decimate (none when absent).
#
# Where clients connect. 127.0.0.1: only programs on this machine (Foxglove on the rig's own
# desktop, or through `ssh -L 8765:127.0.0.1:8765 rig`). Any other address needs TLS (the tls_
# keys below), or the file is refused: whoever reaches it reads every topic of the system, live;
# under systemd the unit's IPAddressAllow= must allow them too (docs/live-view.md).
bind_address: 127.0.0.1
port: 8765
# Connections beyond this are refused (HTTP 503).
max_clients: 16
# A client frame larger than this closes its connection (close code 1009). Clients only send
# subscribe and unsubscribe.
max_message_kb: 64
# Per client and per stream topic (the 1 kHz signals), frames that may wait before the oldest
# are dropped and counted; state topics (supervisor and service status, operator commands) keep
# only their newest sample.
stream_queue_depth: 1000
# Per client, bytes in front of its link at most: websocketpp's buffer and the kernel's bytes not
# yet sent (bytes in flight do not count, so a long fast link keeps its throughput). Beyond, frames
# wait in the queues above, where a state topic keeps its newest. Small keeps a slow link's view
# fresh: over 1 Mbit/s, 16 kB showed the supervisor's state 0.2 s old, 1024 kB 5 s
# (bench/live/slow_link.sh). To watch every sample of a lockstep run, which goes faster than real
# time, raise it (the tests use 1024).
send_buffer_kb: 16
# TLS (wss:// only, TLS 1.2 or later): the server's certificate chain and its key, PEM, both or
# neither; relative paths are this file's directory's. Under systemd the service runs as a user
# of its own in group servo: make the key readable by that group (root:servo, 0640).
# tls_certificate: tls/server.crt
# tls_private_key: tls/server.key
# With it, a client must present a certificate this CA signed (the only login there is).
# tls_client_ca: tls/clients-ca.crt
# Stream topics also served decimated for plotting over a slow link, as TOPIC/minmax_RATEhz:
# every 1/RATE s, two messages of the topic's own type, the first with each field's minimum over
# the interval, the second with its maximum (booleans: all / any; strings: the last value; a NaN
# shows in both), so no spike disappears. Each lags its topic by up to one interval.
decimate:
  - {topic: servo/rig/state, rate_hz: 50}
  - {topic: servo/rig/command, rate_hz: 50}
