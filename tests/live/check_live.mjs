#!/usr/bin/env node
// servo-foxglove checked with Foxglove's own client (@foxglove/ws-protocol) and OMG IDL decoder.
//
//   node check_live.mjs watch URL OUT.json [--samples N]
//     connects with FoxgloveClient; checks serverInfo (capabilities exactly ["time"]) and that
//     every advertised channel is cdr/omgidl with a schema that parses and builds a MessageReader;
//     subscribes to servo/rig/state and servo/supervisor/status, decodes every sample, and once
//     each has N consecutive cycles unsubscribes both and subscribes to servo/reference: the
//     server handles a client's messages in order, so once a reference sample has come, none of
//     the two unsubscribed may follow; the clock (time messages) goes on meanwhile. Writes what
//     it received.
//     For wss://, SERVO_LIVE_TLS_CA names the CA to trust (PEM), and SERVO_LIVE_TLS_CERT with
//     SERVO_LIVE_TLS_KEY a client certificate to present.
//   node check_live.mjs compare OUT.json TRACE.mcap
//     every received sample is, byte for byte and in log time, the trace's message of the same
//     topic and cycle; decoded, their values are equal.
// Exits 1 with the reason on stderr when a check fails.
import { open } from "node:fs/promises";
import { readFileSync, writeFileSync } from "node:fs";

// A CommonJS package: its exports come through the default import.
import wsProtocol from "@foxglove/ws-protocol";
import { parseIDL } from "@foxglove/omgidl-parser";
import { MessageReader } from "@foxglove/omgidl-serialization";
import { McapIndexedReader } from "@mcap/core";
import { FileHandleReadable } from "@mcap/nodejs";
import { loadDecompressHandlers } from "@mcap/support";
import WebSocket from "ws";

const { FoxgloveClient } = wsProtocol;

const WATCHED = ["servo/rig/state", "servo/supervisor/status"];

function fail(message) {
  console.error(`FAIL: ${message}`);
  process.exit(1);
}

function readerFor(schemaName, schemaText) {
  return new MessageReader(schemaName, parseIDL(schemaText));
}

function toHex(view) {
  return Buffer.from(view.buffer, view.byteOffset, view.byteLength).toString("hex");
}

// The longest run of consecutive cycles in a sorted list.
function longestRun(cycles) {
  let best = 0;
  let run = 0;
  for (let i = 0; i < cycles.length; i++) {
    run = i > 0 && cycles[i] === cycles[i - 1] + 1 ? run + 1 : 1;
    best = Math.max(best, run);
  }
  return best;
}

// wss://: the CA to trust, and a client certificate, from SERVO_LIVE_TLS_CA, _CERT and _KEY.
function tlsOptions() {
  const file = (name) => (process.env[name] ? readFileSync(process.env[name]) : undefined);
  return { ca: file("SERVO_LIVE_TLS_CA"), cert: file("SERVO_LIVE_TLS_CERT"), key: file("SERVO_LIVE_TLS_KEY") };
}

async function watch(url, out, wanted) {
  const ws = new WebSocket(url, [FoxgloveClient.SUPPORTED_SUBPROTOCOL], tlsOptions());
  const client = new FoxgloveClient({ ws });
  const state = { info: undefined, channels: new Map(), subs: new Map(), samples: {}, times: [] };
  for (const topic of WATCHED) state.samples[topic] = [];
  let unsubscribed = false;
  let afterMarker = 0;  // reference samples since the unsubscribe
  let lateData = 0;     // samples of an unsubscribed channel after the first reference sample
  let timeAtUnsubscribe;
  let marker;           // the servo/reference subscription

  const done = new Promise((resolve, reject) => {
    const timer = setTimeout(() => reject(new Error("timed out before the checks ended")), 240000);
    client.on("error", (e) => reject(new Error(`client error: ${e?.message ?? e}`)));
    client.on("close", (e) => reject(new Error(`closed by the server: ${e.code} ${e.reason}`)));
    client.on("status", (s) => reject(new Error(`status from the server: ${JSON.stringify(s)}`)));
    client.on("serverInfo", (info) => {
      state.info = info;
    });
    client.on("advertise", (channels) => {
      for (const c of channels) {
        if (c.encoding !== "cdr") reject(new Error(`${c.topic}: encoding ${c.encoding}`));
        if (c.schemaEncoding !== "omgidl")
          reject(new Error(`${c.topic}: schemaEncoding ${c.schemaEncoding}`));
        try {
          state.channels.set(c.id, { ...c, reader: readerFor(c.schemaName, c.schema) });
        } catch (e) {
          reject(new Error(`${c.topic}: schema ${c.schemaName} does not parse: ${e.message}`));
        }
      }
      for (const topic of WATCHED) {
        const c = [...state.channels.values()].find((ch) => ch.topic === topic);
        if (!c) return reject(new Error(`${topic} was not advertised`));
        state.subs.set(client.subscribe(c.id), c);
      }
    });
    client.on("time", (t) => {
      state.times.push(t.timestamp);
    });
    client.on("message", (m) => {
      if (m.subscriptionId === marker) {
        if (++afterMarker === 200) {
          clearTimeout(timer);
          resolve({ timeAtUnsubscribe, timeAfter: state.times.at(-1) });
        }
        return;
      }
      const c = state.subs.get(m.subscriptionId);
      if (!c) {
        // Sent before the server took the unsubscribe: allowed until the marker's first sample.
        if (afterMarker > 0) lateData++;
        return;
      }
      const decoded = c.reader.readMessage(
        new Uint8Array(m.data.buffer, m.data.byteOffset, m.data.byteLength),
      );
      state.samples[c.topic].push({
        cycle: Number(decoded.cycle),
        log_time_ns: m.timestamp.toString(),
        cdr: toHex(m.data),
      });
      if (!unsubscribed &&
          WATCHED.every((topic) => longestRun(state.samples[topic].map((s) => s.cycle)) >= wanted)) {
        for (const id of state.subs.keys()) client.unsubscribe(id);
        state.subs.clear();
        unsubscribed = true;
        timeAtUnsubscribe = state.times.at(-1);
        const reference = [...state.channels.values()].find((ch) => ch.topic === "servo/reference");
        if (!reference) return reject(new Error("servo/reference was not advertised"));
        marker = client.subscribe(reference.id);
      }
    });
  });
  const { timeAtUnsubscribe: before, timeAfter } = await done;
  client.close();

  const caps = state.info?.capabilities;
  if (JSON.stringify(caps) !== JSON.stringify(["time"]))
    fail(`capabilities ${JSON.stringify(caps)}, not ["time"]`);
  if (lateData > 0) fail(`${lateData} samples of unsubscribed channels came after the unsubscribe took effect`);
  if (!(timeAfter > before)) fail(`the clock did not move after unsubscribe (${before} -> ${timeAfter})`);
  for (let i = 1; i < state.times.length; i++)
    if (state.times[i] < state.times[i - 1]) fail("the clock went backwards");
  const report = {
    channels: [...state.channels.values()].map((c) => c.topic),
    samples: state.samples,
    first_time_ns: state.times[0]?.toString(),
    last_time_ns: state.times.at(-1)?.toString(),
  };
  writeFileSync(out, JSON.stringify(report));
  for (const topic of WATCHED)
    console.log(`${topic}: ${state.samples[topic].length} samples, longest consecutive run ` +
                `${longestRun(state.samples[topic].map((s) => s.cycle))}`);
  console.log(`${report.channels.length} channels advertised, every schema parsed; clock ` +
              `${report.first_time_ns}..${report.last_time_ns} ns; unsubscribe stopped the data ` +
              `(${afterMarker} servo/reference samples after it, none of the two)`);
}

async function compare(received, tracePath) {
  const report = JSON.parse(readFileSync(received, "utf8"));
  const handle = await open(tracePath, "r");
  const reader = await McapIndexedReader.Initialize({
    readable: new FileHandleReadable(handle),
    decompressHandlers: await loadDecompressHandlers(),
  });
  const topicOf = new Map([...reader.channelsById.values()].map((c) => [c.id, c]));
  const byKey = new Map();
  for await (const m of reader.readMessages({ topics: WATCHED })) {
    const c = topicOf.get(m.channelId);
    byKey.set(`${c.topic}\u0000${m.sequence}`, m);
  }
  const decoders = new Map();
  for (const c of topicOf.values()) {
    const schema = reader.schemasById.get(c.schemaId);
    decoders.set(c.topic, readerFor(schema.name, new TextDecoder().decode(schema.data)));
  }
  await handle.close();
  let compared = 0;
  for (const topic of WATCHED) {
    for (const s of report.samples[topic]) {
      const m = byKey.get(`${topic}\u0000${s.cycle}`);
      if (!m) fail(`${topic} cycle ${s.cycle}: not in the trace`);
      const traced = Buffer.from(m.data).toString("hex");
      if (traced !== s.cdr) {
        const at = [...traced].findIndex((ch, i) => ch !== s.cdr[i]);
        fail(`${topic} cycle ${s.cycle}: CDR differs from the trace's from byte ${at >> 1}:\n` +
             `  live  ${s.cdr}\n  trace ${traced}`);
      }
      if (m.logTime.toString() !== s.log_time_ns)
        fail(`${topic} cycle ${s.cycle}: log time ${s.log_time_ns}, trace ${m.logTime}`);
      const live = decoders.get(topic).readMessage(Buffer.from(s.cdr, "hex"));
      const trace = decoders.get(topic).readMessage(m.data);
      for (const [field, value] of Object.entries(trace)) {
        const a = live[field];
        const same = typeof value === "number" ? Object.is(a, value) : String(a) === String(value);
        if (!same) fail(`${topic} cycle ${s.cycle} ${field}: live ${a}, trace ${value}`);
      }
      compared++;
    }
  }
  if (compared === 0) fail("nothing to compare");
  console.log(`${compared} live samples equal the trace's, bytes, log times and decoded values`);
}

const [mode, ...args] = process.argv.slice(2);
try {
  if (mode === "watch") {
    const n = args.indexOf("--samples");
    await watch(args[0], args[1], n >= 0 ? Number(args[n + 1]) : 500);
  } else if (mode === "compare") {
    await compare(args[0], args[1]);
  } else {
    fail("usage: check_live.mjs watch URL OUT.json [--samples N] | compare OUT.json TRACE.mcap");
  }
} catch (e) {
  fail(e.message);
}
