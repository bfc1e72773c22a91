#!/usr/bin/env node
// Reads an MCAP file front to back with McapStreamReader, as a tool would read the file of a
// writer that was SIGKILLed, and prints how much it could read as JSON.
//
//   node check_stream.mjs FILE [--min-messages N] [--min-chunks N] [--expect-contiguous]
//
// A file cut short is not an error: the reader simply runs out of complete records, and the
// summary reports truncated: true with the unread tail's size. Corruption inside the readable
// part (bad chunk CRC, undecodable message) is an error. Every message is decoded with
// MessageReader over its channel's IDL schema.
//   --min-messages N / --min-chunks N   fail if fewer were read
//   --expect-contiguous                 sequences on each topic must run 0, 1, 2, ... (no gaps)
// Exits 1 when a check fails.
import { open } from "node:fs/promises";

import { McapStreamReader } from "@mcap/core";
import { loadDecompressHandlers } from "@mcap/support";
import { parseIDL } from "@foxglove/omgidl-parser";
import { MessageReader } from "@foxglove/omgidl-serialization";

function parseArguments(argv) {
  const options = { file: undefined, minMessages: 0, minChunks: 0, contiguous: false };
  for (let i = 0; i < argv.length; i++) {
    if (argv[i] === "--min-messages") options.minMessages = Number(argv[++i]);
    else if (argv[i] === "--min-chunks") options.minChunks = Number(argv[++i]);
    else if (argv[i] === "--expect-contiguous") options.contiguous = true;
    else if (!argv[i].startsWith("--") && options.file === undefined) options.file = argv[i];
    else throw new Error(`unexpected argument ${argv[i]}`);
  }
  if (options.file === undefined) {
    throw new Error("usage: check_stream.mjs FILE [--min-messages N] [--min-chunks N] [--expect-contiguous]");
  }
  return options;
}

async function main() {
  const options = parseArguments(process.argv.slice(2));
  const reader = new McapStreamReader({
    includeChunks: true,
    decompressHandlers: await loadDecompressHandlers(),
    validateCrcs: true,
  });
  const schemas = new Map();
  const channels = new Map();
  const topics = {};
  const problems = [];
  let chunks = 0;
  let messages = 0;
  let bytesRead = 0;
  let sawFooter = false;

  const handle = await open(options.file, "r");
  const buffer = Buffer.alloc(64 * 1024);
  try {
    for (;;) {
      const { bytesRead: got } = await handle.read(buffer, 0, buffer.length, bytesRead);
      if (got === 0) break;
      bytesRead += got;
      reader.append(new Uint8Array(buffer.buffer, buffer.byteOffset, got).slice());
      for (let record; (record = reader.nextRecord()); ) {
        switch (record.type) {
          case "Schema":
            schemas.set(record.id, new MessageReader(record.name, parseIDL(new TextDecoder().decode(record.data))));
            break;
          case "Channel":
            channels.set(record.id, record);
            break;
          case "Chunk":
            chunks++;
            break;
          case "Message": {
            const channel = channels.get(record.channelId);
            const decoded = schemas.get(channel.schemaId).readMessage(record.data);
            const topic = (topics[channel.topic] ??= { count: 0, firstSequence: record.sequence, lastSequence: undefined, last: undefined });
            if (options.contiguous && record.sequence !== topic.count) {
              problems.push(`${channel.topic}: sequence ${record.sequence} where ${topic.count} was expected`);
            }
            topic.count++;
            topic.lastSequence = record.sequence;
            topic.last = decoded;
            messages++;
            break;
          }
          case "Footer":
            sawFooter = true;
            break;
          default:
            break;
        }
      }
    }
  } catch (error) {
    // Raised by the readable part of the file, not by its end: that is corruption.
    problems.push(`stream reader: ${error.message}`);
  } finally {
    await handle.close();
  }

  if (messages < options.minMessages) problems.push(`read ${messages} messages, wanted at least ${options.minMessages}`);
  if (chunks < options.minChunks) problems.push(`read ${chunks} chunks, wanted at least ${options.minChunks}`);
  const summary = {
    ok: problems.length === 0,
    file: options.file,
    bytes: bytesRead,
    complete: reader.done() && sawFooter,
    truncated: !reader.done(),
    unreadTailBytes: reader.done() ? 0 : reader.bytesRemaining(),
    chunks,
    messages,
    topics,
    problems,
  };
  console.log(JSON.stringify(summary, (_key, item) => {
    if (typeof item === "bigint") return item.toString();
    if (ArrayBuffer.isView(item)) return Array.from(item);
    return item;
  }, 2));
  process.exit(summary.ok ? 0 : 1);
}

main().catch((error) => {
  console.error(`check_stream: ${error.message}`);
  process.exit(1);
});
