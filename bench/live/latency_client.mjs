#!/usr/bin/env node
// One bench client of servo-foxglove: subscribes to every channel, and for SECONDS records, per
// message, the wall clock at receipt minus the message's log time. In real time a log time is the
// wall clock at the release of the sample's cycle (the rig's CLOCK_REALTIME, this host), so the
// difference is release -> client receipt. Prints one JSON line: messages, median and p99 (us),
// and its own port (the server's log names clients by address:port).
//
//   node latency_client.mjs URL SECONDS    (ws from $SERVO_LIVE_NODE_MODULES)
import { createRequire } from "node:module";

const require = createRequire(`${process.env.SERVO_LIVE_NODE_MODULES}/`);
const WebSocket = require("ws");
const [url, secondsArg] = process.argv.slice(2);
const seconds = Number(secondsArg ?? 10);

const ws = new WebSocket(url, ["foxglove.websocket.v1"]);
const latencies = [];
let measuring = false;
ws.on("message", (data, binary) => {
  if (!binary) {
    const m = JSON.parse(data.toString());
    if (m.op === "advertise") {
      ws.send(JSON.stringify({
        op: "subscribe",
        subscriptions: m.channels.map((c, i) => ({ id: i + 1, channelId: c.id })),
      }));
      setTimeout(() => (measuring = true), 1000);  // past the first samples' burst
      setTimeout(finish, 1000 + seconds * 1000);
    }
    return;
  }
  if (!measuring || data[0] !== 0x01) return;
  const nowNs = BigInt(Math.round((performance.timeOrigin + performance.now()) * 1e3)) * 1000n;
  const logNs = data.readBigUInt64LE(5);
  latencies.push(Number(nowNs - logNs) / 1e3);
});
ws.on("error", (e) => {
  console.error(`latency client: ${e.message}`);
  process.exit(1);
});

function finish() {
  latencies.sort((a, b) => a - b);
  const at = (q) => latencies[Math.min(latencies.length - 1, Math.floor(q * latencies.length))];
  console.log(JSON.stringify({
    messages: latencies.length,
    median_us: at(0.5),
    p99_us: at(0.99),
    max_us: latencies.at(-1),
    local_port: ws._socket?.localPort,
  }));
  ws.close();
  process.exit(0);
}
