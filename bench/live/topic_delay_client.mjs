#!/usr/bin/env node
// A bench client of servo-foxglove: subscribes to the given topics and, for SECONDS after the
// first second, records per topic each message's delay, the wall clock at receipt minus its log
// time (in real time the rig's wall clock at the cycle's release, this host's clock too), and
// for a decimated channel (".../minmax_...") the intervals it saw. Prints one JSON line: per
// topic messages, messages/s, median / p99 / max delay (ms) and, for a decimated one, the
// intervals missing between the first and the last it got.
//
//   node topic_delay_client.mjs URL SECONDS TOPIC...   (ws from $SERVO_LIVE_NODE_MODULES;
//                                                       wss: $SERVO_LIVE_TLS_CA)
import { createRequire } from "node:module";
import { readFileSync } from "node:fs";

const require = createRequire(`${process.env.SERVO_LIVE_NODE_MODULES}/`);
const WebSocket = require("ws");
const [url, secondsArg, ...topics] = process.argv.slice(2);
const seconds = Number(secondsArg);
const ca = process.env.SERVO_LIVE_TLS_CA ? readFileSync(process.env.SERVO_LIVE_TLS_CA) : undefined;

const ws = new WebSocket(url, ["foxglove.websocket.v1"], { ca });
const bySubscription = new Map();  // id -> {topic, delays, intervals}
let measuring = false;
ws.on("message", (data, binary) => {
  if (!binary) {
    const m = JSON.parse(data.toString());
    if (m.op !== "advertise") return;
    const subscriptions = [];
    for (const topic of topics) {
      const c = m.channels.find((ch) => ch.topic === topic);
      if (!c) {
        console.error(`${topic} was not advertised`);
        process.exit(1);
      }
      const id = subscriptions.length + 1;
      const rate = /minmax_([\d.]+)hz$/.exec(topic);
      bySubscription.set(id, { topic, delays: [], intervalNs: rate ? BigInt(Math.round(1e9 / Number(rate[1]))) : 0n, intervals: new Set() });
      subscriptions.push({ id, channelId: c.id });
    }
    ws.send(JSON.stringify({ op: "subscribe", subscriptions }));
    setTimeout(() => (measuring = true), 1000);
    setTimeout(finish, 1000 + seconds * 1000);
    return;
  }
  if (!measuring || data[0] !== 0x01) return;
  const s = bySubscription.get(data.readUInt32LE(1));
  if (!s) return;
  const nowNs = BigInt(Math.round((performance.timeOrigin + performance.now()) * 1e3)) * 1000n;
  const logNs = data.readBigUInt64LE(5);
  s.delays.push(Number(nowNs - logNs) / 1e6);
  if (s.intervalNs > 0n) s.intervals.add(logNs / s.intervalNs);
});
ws.on("error", (e) => {
  console.error(`client: ${e.message}`);
  process.exit(1);
});

function finish() {
  const out = {};
  for (const s of bySubscription.values()) {
    const d = s.delays.sort((a, b) => a - b);
    const at = (q) => (d.length ? d[Math.min(d.length - 1, Math.floor(q * d.length))] : null);
    const row = { messages: d.length, per_s: d.length / seconds, median_ms: at(0.5), p99_ms: at(0.99), max_ms: d.at(-1) ?? null };
    if (s.intervalNs > 0n && s.intervals.size) {
      const ks = [...s.intervals].sort((a, b) => (a < b ? -1 : 1));
      row.intervals_missing = Number(ks.at(-1) - ks[0] + 1n) - ks.length;
    }
    out[s.topic] = row;
  }
  console.log(JSON.stringify(out));
  ws.close();
  setTimeout(() => process.exit(0), 200);
}
