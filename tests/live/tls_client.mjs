#!/usr/bin/env node
// One connection to servo-foxglove and what became of it, for the TLS checks:
//   node tls_client.mjs URL served|refused [--ca CA.pem] [--cert CERT.pem --key KEY.pem]
// served: the server's advertise came (prints how many channels); refused: the connection
// failed or closed without one (prints why). Exits 1 when the other happened, or nothing within
// 15 s.
import { readFileSync } from "node:fs";
import WebSocket from "ws";

const [url, expected, ...rest] = process.argv.slice(2);
const option = (name) => {
  const i = rest.indexOf(name);
  return i >= 0 ? readFileSync(rest[i + 1]) : undefined;
};
if (expected !== "served" && expected !== "refused") {
  console.error("usage: tls_client.mjs URL served|refused [--ca F] [--cert F --key F]");
  process.exit(2);
}

function end(outcome, detail) {
  console.log(`${outcome}: ${detail}`);
  process.exit(outcome === expected ? 0 : 1);
}

setTimeout(() => end("nothing", "no advertise and no failure within 15 s"), 15000);
const ws = new WebSocket(url, ["foxglove.websocket.v1"], {
  ca: option("--ca"),
  cert: option("--cert"),
  key: option("--key"),
});
ws.on("message", (data, binary) => {
  if (binary) return;
  const m = JSON.parse(data.toString());
  if (m.op === "advertise") {
    ws.close();
    end("served", `${m.channels.length} channels advertised`);
  }
});
ws.on("error", (e) => end("refused", `${e.code ?? ""} ${e.message}`.trim()));
ws.on("close", (code, reason) => end("refused", `closed ${code} ${reason}`));
