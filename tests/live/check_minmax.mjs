#!/usr/bin/env node
// servo-foxglove's min/max decimated channels, checked with Foxglove's own client and decoder
// against the full-rate trace of the same run.
//
//   node check_minmax.mjs watch URL TOPIC N OUT.json
//     subscribes to the decimated TOPIC (advertised cdr/omgidl, its schema parsing) and writes
//     the first N messages it receives (log time and CDR).
//   node check_minmax.mjs compare OUT.json TRACE.mcap SOURCE_TOPIC RATE_HZ
//     groups the received messages and the trace's SOURCE_TOPIC messages by interval of 1/RATE_HZ
//     s of log time. Every interval but the first received (the server may have joined the bus
//     within it) must be: for one sample, that sample's bytes; else two messages, the first at
//     the interval's first log time with each field's minimum, the second at its last with each
//     field's maximum (booleans: all / any; strings: the last value; a NaN wins both), equal to
//     the values computed here from the trace, bit for bit. Prints how far the plain decimation
//     (an interval's first sample) would have missed each field's extremes.
// Exits 1 with the reason on stderr when a check fails.
import { open } from "node:fs/promises";
import { readFileSync, writeFileSync } from "node:fs";

import wsProtocol from "@foxglove/ws-protocol";
import { parseIDL } from "@foxglove/omgidl-parser";
import { MessageReader } from "@foxglove/omgidl-serialization";
import { McapIndexedReader } from "@mcap/core";
import { FileHandleReadable } from "@mcap/nodejs";
import { loadDecompressHandlers } from "@mcap/support";
import WebSocket from "ws";

const { FoxgloveClient } = wsProtocol;

function fail(message) {
  console.error(`FAIL: ${message}`);
  process.exit(1);
}

const hex = (view) => Buffer.from(view.buffer, view.byteOffset, view.byteLength).toString("hex");

async function watch(url, topic, wanted, out) {
  const ws = new WebSocket(url, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]);
  const client = new FoxgloveClient({ ws });
  const received = [];
  let channel;
  await new Promise((resolve, reject) => {
    const timer = setTimeout(() => reject(new Error(`timed out with ${received.length} messages`)), 120000);
    client.on("error", (e) => reject(new Error(`client error: ${e?.message ?? e}`)));
    client.on("close", (e) => reject(new Error(`closed by the server: ${e.code} ${e.reason}`)));
    client.on("advertise", (channels) => {
      channel = channels.find((c) => c.topic === topic);
      if (!channel) return reject(new Error(`${topic} was not advertised`));
      if (channel.encoding !== "cdr" || channel.schemaEncoding !== "omgidl")
        return reject(new Error(`${topic}: ${channel.encoding}/${channel.schemaEncoding}`));
      new MessageReader(channel.schemaName, parseIDL(channel.schema));  // parses, or throws
      client.subscribe(channel.id);
    });
    client.on("message", (m) => {
      received.push({ log_time_ns: m.timestamp.toString(), cdr: hex(m.data) });
      if (received.length === wanted) {
        clearTimeout(timer);
        resolve();
      }
    });
  });
  client.close();
  writeFileSync(out, JSON.stringify({ topic, schema: channel.schemaName, received }));
  console.log(`${topic} (${channel.schemaName}): ${received.length} messages`);
}

// The interval's extremes of each field, as the server is to compute them.
function extremes(samples) {
  const min = {};
  const max = {};
  for (const field of Object.keys(samples[0])) {
    const values = samples.map((s) => s[field]);
    const v0 = values[0];
    if (typeof v0 === "boolean") {
      min[field] = values.every((v) => v);
      max[field] = values.some((v) => v);
    } else if (typeof v0 === "string") {
      min[field] = max[field] = values.at(-1);
    } else if (typeof v0 === "bigint") {
      min[field] = values.reduce((a, b) => (b < a ? b : a));
      max[field] = values.reduce((a, b) => (b > a ? b : a));
    } else if (values.some((v) => Number.isNaN(v))) {
      min[field] = max[field] = NaN;
    } else {
      min[field] = values.reduce((a, b) => (b < a ? b : a));
      max[field] = values.reduce((a, b) => (b > a ? b : a));
    }
  }
  return { min, max };
}

function expectFields(what, got, want) {
  for (const [field, value] of Object.entries(want)) {
    const a = got[field];
    const same = typeof value === "number" ? Object.is(a, value) : a === value;
    if (!same) fail(`${what} ${field}: received ${a}, the trace's samples give ${value}`);
  }
}

async function compare(outPath, tracePath, sourceTopic, rateHz) {
  const report = JSON.parse(readFileSync(outPath, "utf8"));
  const periodNs = BigInt(Math.round(1e9 / rateHz));
  const handle = await open(tracePath, "r");
  const reader = await McapIndexedReader.Initialize({
    readable: new FileHandleReadable(handle),
    decompressHandlers: await loadDecompressHandlers(),
  });
  const channel = [...reader.channelsById.values()].find((c) => c.topic === sourceTopic);
  if (!channel) fail(`${sourceTopic} is not in the trace`);
  const schema = reader.schemasById.get(channel.schemaId);
  if (schema.name !== report.schema) fail(`schema ${report.schema}, the trace's ${schema.name}`);
  const decoder = new MessageReader(schema.name, parseIDL(new TextDecoder().decode(schema.data)));
  const source = new Map();  // interval -> [{log, bytes, value}]
  for await (const m of reader.readMessages({ topics: [sourceTopic] })) {
    const k = m.logTime / periodNs;
    if (!source.has(k)) source.set(k, []);
    source.get(k).push({ log: m.logTime, bytes: Buffer.from(m.data).toString("hex"), value: decoder.readMessage(m.data) });
  }
  await handle.close();
  const live = new Map();
  for (const r of report.received) {
    const log = BigInt(r.log_time_ns);
    const k = log / periodNs;
    if (!live.has(k)) live.set(k, []);
    live.get(k).push({ log, bytes: r.cdr, value: decoder.readMessage(Buffer.from(r.cdr, "hex")) });
  }
  const intervals = [...live.keys()].sort((a, b) => (a < b ? -1 : 1));
  let checked = 0;
  let pairs = 0;
  const naiveMiss = {};  // field -> the largest |extreme - first sample| over the intervals
  for (const k of intervals.slice(1)) {
    const got = live.get(k);
    const want = source.get(k);
    if (!want) fail(`interval ${k}: received ${got.length} messages, the trace has no sample in it`);
    if (k === intervals.at(-1) && got.length < Math.min(2, want.length)) continue;  // cut by N
    if (want.length === 1) {
      if (got.length !== 1 || got[0].bytes !== want[0].bytes || got[0].log !== want[0].log)
        fail(`interval ${k}: one sample in the trace, not sent as itself`);
    } else {
      if (got.length !== 2) fail(`interval ${k}: ${got.length} messages for ${want.length} samples`);
      if (got[0].log !== want[0].log || got[1].log !== want.at(-1).log)
        fail(`interval ${k}: log times ${got[0].log}/${got[1].log}, samples from ${want[0].log} to ${want.at(-1).log}`);
      const { min, max } = extremes(want.map((s) => s.value));
      expectFields(`interval ${k} minimum`, got[0].value, min);
      expectFields(`interval ${k} maximum`, got[1].value, max);
      for (const [field, v0] of Object.entries(want[0].value)) {
        if (typeof v0 !== "number") continue;
        const miss = Math.max(Math.abs(max[field] - v0), Math.abs(v0 - min[field]));
        naiveMiss[field] = Math.max(naiveMiss[field] ?? 0, miss);
      }
      pairs++;
    }
    checked++;
  }
  if (checked < 10 || pairs === 0) fail(`only ${checked} intervals (${pairs} of several samples) to check`);
  console.log(`${checked} intervals of ${1e3 / rateHz} ms, ${pairs} of them min/max pairs: every field ` +
              `equal to the extremes of the trace's ${sourceTopic} samples`);
  const shown = ["motor_speed", "measured_current", "load_speed"].filter((f) => f in naiveMiss);
  console.log("a plain decimation (each interval's first sample) would miss up to: " +
              shown.map((f) => `${f} ${naiveMiss[f].toPrecision(3)}`).join(", "));
}

const [mode, ...args] = process.argv.slice(2);
try {
  if (mode === "watch") await watch(args[0], args[1], Number(args[2]), args[3]);
  else if (mode === "compare") await compare(args[0], args[1], args[2], Number(args[3]));
  else fail("usage: check_minmax.mjs watch URL TOPIC N OUT.json | compare OUT.json TRACE.mcap SOURCE_TOPIC RATE_HZ");
} catch (e) {
  fail(e.message);
}
