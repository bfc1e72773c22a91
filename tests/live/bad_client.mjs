#!/usr/bin/env node
// One bad client against servo-foxglove while a good one (Foxglove's own client, subscribed to
// servo/rig/state) is served: the bad one is refused or closed with a clear reason, the good one
// keeps receiving data, and a new client is still accepted.
//
//   node bad_client.mjs URL KIND [--max-clients N]
//     subprotocol   a handshake without foxglove.websocket.v1: HTTP 400 naming it
//     json          malformed JSON: status error, then close 1002 "malformed JSON"
//     channel       subscribe to a channel that does not exist: close 1008 naming it
//     big           a 10 MB frame: close 1009 (message too big), or a reset while it still sends
//     binary        a binary frame (client publishing): close 1003, read-only
//     many          200 connections: N (max_clients) served in all, the rest HTTP 503
// Exits 1 with the reason on stderr when a check fails.
// A CommonJS package: its exports come through the default import.
import wsProtocol from "@foxglove/ws-protocol";
import WebSocket from "ws";

const { FoxgloveClient } = wsProtocol;

const SUBPROTOCOL = FoxgloveClient.SUPPORTED_SUBPROTOCOL;

function fail(message) {
  console.error(`FAIL: ${message}`);
  process.exit(1);
}

function within(ms, promise, what) {
  return Promise.race([
    promise,
    new Promise((_, reject) => setTimeout(() => reject(new Error(`timed out: ${what}`)), ms)),
  ]);
}

const sleep = (ms) => new Promise((resolve) => setTimeout(resolve, ms));

// Foxglove's client, subscribed to servo/rig/state, counting what it receives.
function goodClient(url) {
  const ws = new WebSocket(url, [SUBPROTOCOL]);
  const client = new FoxgloveClient({ ws });
  const good = { messages: 0, closed: undefined, client };
  good.ready = new Promise((resolve, reject) => {
    client.on("advertise", (channels) => {
      const rig = channels.find((c) => c.topic === "servo/rig/state");
      if (!rig) return reject(new Error("servo/rig/state not advertised"));
      client.subscribe(rig.id);
      resolve();
    });
    client.on("error", (e) => reject(new Error(`good client: ${e?.message ?? e}`)));
  });
  client.on("message", () => good.messages++);
  client.on("close", (e) => (good.closed = `${e.code} ${e.reason}`));
  return good;
}

// A raw connection: its close code and reason, and any status message before the close.
function rawClient(url, protocols = [SUBPROTOCOL], options = {}) {
  const ws = new WebSocket(url, protocols, options);
  const result = { ws, statuses: [] };
  result.opened = new Promise((resolve, reject) => {
    ws.on("open", resolve);
    ws.on("unexpected-response", (req, res) => {
      let body = "";
      res.on("data", (d) => (body += d));
      res.on("end", () => reject(Object.assign(new Error("refused"), { status: res.statusCode, body })));
    });
    ws.on("error", (e) => reject(e));
  });
  result.closed = new Promise((resolve) => {
    ws.on("close", (code, reason) => resolve({ code, reason: reason.toString() }));
  });
  ws.on("message", (data, binary) => {
    if (!binary) {
      const m = JSON.parse(data.toString());
      if (m.op === "status") result.statuses.push(m);
    }
  });
  return result;
}

async function expectRefusedHandshake(url, protocols, status, text) {
  const c = rawClient(url, protocols);
  try {
    await within(5000, c.opened, "the refused handshake");
  } catch (e) {
    if (e.status !== status) fail(`handshake ${JSON.stringify(protocols)}: ${e.status ?? e.message}, not HTTP ${status}`);
    if (!e.body.includes(text)) fail(`HTTP ${status} body '${e.body.trim()}' does not say '${text}'`);
    return e.body.trim();
  }
  fail(`handshake ${JSON.stringify(protocols)} was accepted`);
}

// `alsoReset`: the server may drop the TCP connection right after its close frame while the
// client is still writing (websocketpp does for a terminal code such as 1009): the kernel then
// resets it and the client sees 1006 without the frame. The server's log still names the reason.
async function expectClosed(c, send, code, text, alsoReset = false) {
  await within(5000, c.opened, "the bad client's connection");
  send(c.ws);
  const closed = await within(10000, c.closed, "the close of the bad client");
  if (alsoReset && closed.code === 1006) return "1006 (reset while still sending)";
  if (closed.code !== code) fail(`closed with ${closed.code} '${closed.reason}', not ${code}`);
  if (!closed.reason.includes(text)) fail(`close reason '${closed.reason}' does not say '${text}'`);
  return `${closed.code} '${closed.reason}'`;
}

async function run(url, kind, maxClients) {
  const good = goodClient(url);
  await within(10000, good.ready, "the good client's subscription");
  await within(20000, (async () => { while (good.messages === 0) await sleep(20); })(), "data for the good client");

  let outcome;
  if (kind === "subprotocol") {
    outcome = await expectRefusedHandshake(url, ["not-foxglove"], 400, SUBPROTOCOL);
    await expectRefusedHandshake(url, [], 400, SUBPROTOCOL);
  } else if (kind === "json") {
    const c = rawClient(url);
    outcome = await expectClosed(c, (ws) => ws.send("{not json"), 1002, "malformed JSON");
    if (!c.statuses.some((s) => s.level === 2 && s.message === "malformed JSON"))
      fail("no status error before the close");
  } else if (kind === "channel") {
    const c = rawClient(url);
    const request = { op: "subscribe", subscriptions: [{ id: 1, channelId: 999 }] };
    outcome = await expectClosed(c, (ws) => ws.send(JSON.stringify(request)), 1008, "no channel 999");
  } else if (kind === "big") {
    const c = rawClient(url, [SUBPROTOCOL], { maxPayload: 0 });
    const frame = JSON.stringify({ op: "subscribe", subscriptions: [], pad: "x".repeat(10 * 1024 * 1024) });
    outcome = await expectClosed(c, (ws) => ws.send(frame), 1009, "too large", true);
  } else if (kind === "binary") {
    const c = rawClient(url);
    outcome = await expectClosed(c, (ws) => ws.send(Buffer.from([1, 1, 0, 0, 0, 0])), 1003, "read-only");
  } else if (kind === "many") {
    const clients = Array.from({ length: 200 }, () => rawClient(url));
    const results = await Promise.allSettled(clients.map((c) => within(20000, c.opened, "a handshake")));
    const accepted = results.filter((r) => r.status === "fulfilled").length;
    const refused = results.filter((r) => r.status === "rejected" && r.reason.status === 503);
    if (accepted !== maxClients - 1)
      fail(`${accepted} of 200 accepted beside the good client, not ${maxClients - 1}`);
    if (refused.length !== 200 - accepted) fail(`${200 - accepted - refused.length} failed otherwise than HTTP 503`);
    if (!refused[0].reason.body.includes("max_clients")) fail(`503 body '${refused[0].reason.body}'`);
    for (const c of clients) c.ws.terminate();
    await sleep(500);
    outcome = `${accepted} accepted, ${refused.length} refused: ${refused[0].reason.body.trim()}`;
  } else {
    fail(`unknown kind ${kind}`);
  }

  // The good client was served on, and a new one is accepted and advertised to.
  const before = good.messages;
  await within(10000, (async () => { while (good.messages === before) await sleep(20); })(),
               "data for the good client after the bad one");
  if (good.closed) fail(`the good client was closed: ${good.closed}`);
  const fresh = goodClient(url);
  await within(10000, fresh.ready, "a new client after the bad one");
  fresh.client.close();
  good.client.close();
  console.log(`${kind}: ${outcome}; the good client received ${good.messages} messages, and a new one was served`);
}

const [url, kind, ...rest] = process.argv.slice(2);
const m = rest.indexOf("--max-clients");
try {
  await run(url, kind, m >= 0 ? Number(rest[m + 1]) : 16);
  process.exit(0);
} catch (e) {
  fail(e.message);
}
