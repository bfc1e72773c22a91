#!/usr/bin/env node
// A client that stops reading: subscribes to every channel, reads for 2 s, then stops reading
// its socket for STALL seconds (the server's sends back up), then reads again for 2 s. Prints one
// line a phase with its time (ms since the Unix epoch), for the test to match against the
// server's RSS and STATUS=; fails if the server closed it or nothing came after the stall.
//
//   node stalled_client.mjs URL [STALL_S]
import WebSocket from "ws";

const [url, stallArg] = process.argv.slice(2);
const stallS = Number(stallArg ?? 5);
const sleep = (ms) => new Promise((resolve) => setTimeout(resolve, ms));

function fail(message) {
  console.error(`FAIL: ${message}`);
  process.exit(1);
}

const ws = new WebSocket(url, ["foxglove.websocket.v1"]);
let frames = 0;
let closed;
ws.on("close", (code, reason) => (closed = `${code} ${reason}`));
ws.on("error", (e) => fail(`socket error: ${e.message}`));
const advertised = new Promise((resolve) => {
  ws.on("message", (data, binary) => {
    if (binary) {
      frames++;
      return;
    }
    const m = JSON.parse(data.toString());
    if (m.op === "advertise") resolve(m.channels);
  });
});
const channels = await Promise.race([advertised, sleep(10000).then(() => fail("no advertise"))]);
ws.send(JSON.stringify({
  op: "subscribe",
  subscriptions: channels.map((c, i) => ({ id: i + 1, channelId: c.id })),
}));
await sleep(2000);
console.log(`port ${ws._socket.localPort}`);
console.log(`reading ${Date.now()} ${frames}`);
if (frames === 0) fail("nothing came before the stall");
ws._socket.pause();
console.log(`stalled ${Date.now()} ${frames}`);
await sleep(stallS * 1000);
const atResume = frames;
console.log(`resumed ${Date.now()} ${frames}`);
ws._socket.resume();
await sleep(2000);
console.log(`done ${Date.now()} ${frames}`);
if (closed) fail(`the server closed the stalled client: ${closed}`);
if (frames <= atResume) fail("nothing came after the stall");
ws.close();
process.exit(0);
