#!/usr/bin/env node
// Validates complete servo MCAP traces with Foxglove's readers and prints a JSON summary.
//
//   node check_trace.mjs FILE... [--expect-counts JSON] [--csv EXPECTED.csv]
//
// For each file: McapIndexedReader (summary CRC checked on open), the DataEnd data-section CRC,
// every SummaryOffset group, every message read through the chunk and message indexes with chunk
// CRC validation, decoded with MessageReader over parseIDL(schema) rooted at the schema name, and
// Statistics compared with the counted messages. With several files (a rotated run) counts and
// the CSV apply to all of them together.
//   --expect-counts '{"/servo/sample": 2000}'   messages per topic, over all files
//   --csv EXPECTED.csv   rows "topic,sequence,field,value": each named message field (or
//                        @log_time / @publish_time) must decode to exactly that value
// Exits 1 on the first failed check, with the reason on stderr.
import { open } from "node:fs/promises";
import { readFileSync } from "node:fs";
import { crc32 } from "node:zlib";

import { McapIndexedReader } from "@mcap/core";
import { FileHandleReadable } from "@mcap/nodejs";
import { loadDecompressHandlers } from "@mcap/support";
import { parseIDL } from "@foxglove/omgidl-parser";
import { MessageReader } from "@foxglove/omgidl-serialization";

class CheckFailure extends Error {}

function check(condition, message) {
  if (!condition) throw new CheckFailure(message);
}

function parseArguments(argv) {
  const files = [];
  let expectCounts;
  let csvPath;
  for (let i = 0; i < argv.length; i++) {
    if (argv[i] === "--expect-counts") {
      expectCounts = JSON.parse(argv[++i]);
    } else if (argv[i] === "--csv") {
      csvPath = argv[++i];
    } else if (argv[i].startsWith("--")) {
      throw new CheckFailure(`unknown option ${argv[i]}`);
    } else {
      files.push(argv[i]);
    }
  }
  check(files.length > 0, "usage: check_trace.mjs FILE... [--expect-counts JSON] [--csv FILE]");
  return { files, expectCounts, csvPath };
}

// Map "topic\u0000sequence" -> [[field, value], ...]
function loadExpectations(csvPath) {
  const expected = new Map();
  const lines = readFileSync(csvPath, "utf8").split("\n").filter((line) => line.length > 0);
  check(lines[0] === "topic,sequence,field,value", `${csvPath}: unexpected CSV header`);
  for (const line of lines.slice(1)) {
    const [topic, sequence, field, value] = line.split(",");
    const key = `${topic}\u0000${sequence}`;
    if (!expected.has(key)) expected.set(key, []);
    expected.get(key).push([field, value]);
  }
  return expected;
}

function fieldValue(message, decoded, field) {
  if (field === "@log_time") return message.logTime;
  if (field === "@publish_time") return message.publishTime;
  const match = /^(\w+)(?:\[(\d+)\])?$/.exec(field);
  check(match, `bad field name ${field}`);
  const value = decoded[match[1]];
  return match[2] === undefined ? value : value[Number(match[2])];
}

function matchesExactly(actual, text) {
  switch (typeof actual) {
    case "bigint":
      return actual === BigInt(text);
    case "number":
      return Object.is(actual, Number(text));  // exact, -0 included
    case "boolean":
      return String(actual) === text;
    default:
      return String(actual) === text;
  }
}

function toJson(value) {
  return JSON.stringify(
    value,
    (_key, item) => {
      if (typeof item === "bigint") return item.toString();
      if (ArrayBuffer.isView(item)) return Array.from(item);
      if (item instanceof Map) return Object.fromEntries(item);
      return item;
    },
    2,
  );
}

async function readBytes(handle, offset, length) {
  const buffer = Buffer.alloc(length);
  let done = 0;
  while (done < length) {
    const { bytesRead } = await handle.read(buffer, done, length - done, offset + done);
    check(bytesRead > 0, "unexpected end of file");
    done += bytesRead;
  }
  return buffer;
}

async function checkSummaryOffsets(handle, reader) {
  for (const [opcode, group] of reader.summaryOffsetsByOpcode) {
    const bytes = await readBytes(handle, Number(group.groupStart), Number(group.groupLength));
    let position = 0;
    let records = 0;
    while (position < bytes.length) {
      check(bytes[position] === opcode, `summary group 0x${opcode.toString(16)} holds opcode ${bytes[position]}`);
      position += 9 + Number(bytes.readBigUInt64LE(position + 1));
      records++;
    }
    check(position === bytes.length, `summary group 0x${opcode.toString(16)} length mismatch`);
    check(records > 0, `summary group 0x${opcode.toString(16)} is empty`);
  }
  for (const needed of [0x03, 0x04, 0x08, 0x0b]) {
    check(reader.summaryOffsetsByOpcode.has(needed), `no SummaryOffset for opcode 0x${needed.toString(16)}`);
  }
}

async function checkFile(path, decompressHandlers, totals, expectations) {
  const handle = await open(path, "r");
  try {
    const reader = await McapIndexedReader.Initialize({
      readable: new FileHandleReadable(handle),
      decompressHandlers,
    });
    check(reader.header.profile === "", `profile is "${reader.header.profile}"`);
    check(reader.header.library.startsWith("servo "), `library is "${reader.header.library}"`);

    // The indexed reader does not check the data section CRC: everything before DataEnd.
    check(reader.dataSectionCrc !== undefined, "DataEnd carries no data section CRC");
    const dataSection = await readBytes(handle, 0, Number(reader.dataEndOffset));
    check(crc32(dataSection) === reader.dataSectionCrc, "data section CRC mismatch");
    check(reader.footer.summaryCrc !== 0, "footer carries no summary CRC");  // checked on open
    await checkSummaryOffsets(handle, reader);

    const decoders = new Map();
    for (const [id, schema] of reader.schemasById) {
      check(schema.encoding === "omgidl", `schema ${schema.name} encoding ${schema.encoding}`);
      const idl = new TextDecoder().decode(schema.data);
      decoders.set(id, new MessageReader(schema.name, parseIDL(idl)));
    }
    for (const channel of reader.channelsById.values()) {
      check(channel.messageEncoding === "cdr", `${channel.topic} encoding ${channel.messageEncoding}`);
      check(decoders.has(channel.schemaId), `${channel.topic} has no schema`);
    }

    const counts = new Map();
    const perTopic = {};
    for await (const message of reader.readMessages({ validateCrcs: true })) {
      const channel = reader.channelsById.get(message.channelId);
      const decoded = decoders.get(channel.schemaId).readMessage(message.data);
      counts.set(message.channelId, (counts.get(message.channelId) ?? 0n) + 1n);
      const entry = (perTopic[channel.topic] ??= { count: 0, first: undefined, last: undefined });
      entry.count++;
      const summary = { sequence: message.sequence, logTime: message.logTime, message: decoded };
      entry.first ??= summary;
      entry.last = summary;
      totals.counts[channel.topic] = (totals.counts[channel.topic] ?? 0) + 1;

      if (expectations) {
        const key = `${channel.topic}\u0000${message.sequence}`;
        const fields = expectations.get(key);
        check(fields, `${channel.topic} #${message.sequence}: not in the expected CSV`);
        for (const [field, text] of fields) {
          const actual = fieldValue(message, decoded, field);
          check(matchesExactly(actual, text),
                `${channel.topic} #${message.sequence} ${field}: decoded ${actual}, expected ${text}`);
        }
        expectations.delete(key);
      }
    }

    const statistics = reader.statistics;
    check(statistics !== undefined, "no Statistics record");
    let total = 0n;
    for (const count of counts.values()) total += count;
    check(statistics.messageCount === total,
          `Statistics.message_count ${statistics.messageCount} != ${total} messages read`);
    for (const [channelId, count] of statistics.channelMessageCounts) {
      check((counts.get(channelId) ?? 0n) === count,
            `channel ${channelId}: Statistics says ${count}, read ${counts.get(channelId) ?? 0n}`);
    }
    for (const channelId of counts.keys()) {
      check(statistics.channelMessageCounts.has(channelId), `channel ${channelId} missing from Statistics`);
    }
    check(statistics.chunkCount === reader.chunkIndexes.length, "Statistics.chunk_count != chunk indexes");

    const metadata = {};
    for await (const record of reader.readMetadata()) {
      metadata[record.name] = Object.fromEntries(record.metadata);
    }
    check(metadata["servo.drops"] !== undefined, "no servo.drops metadata");
    totals.dropsReported += Number(metadata["servo.drops"].dropped_in_file);

    return {
      file: path,
      library: reader.header.library,
      chunks: reader.chunkIndexes.length,
      compression: [...new Set(reader.chunkIndexes.map((index) => index.compression))],
      messages: total,
      channels: perTopic,
      metadata,
    };
  } finally {
    await handle.close();
  }
}

async function main() {
  const { files, expectCounts, csvPath } = parseArguments(process.argv.slice(2));
  const decompressHandlers = await loadDecompressHandlers();
  const expectations = csvPath ? loadExpectations(csvPath) : undefined;
  const totals = { counts: {}, dropsReported: 0 };
  const results = [];
  for (const file of files) {
    try {
      results.push(await checkFile(file, decompressHandlers, totals, expectations));
    } catch (error) {
      throw new CheckFailure(`${file}: ${error.message}`);
    }
  }
  if (expectCounts) {
    for (const topic of new Set([...Object.keys(expectCounts), ...Object.keys(totals.counts)])) {
      check((totals.counts[topic] ?? 0) === expectCounts[topic],
            `${topic}: read ${totals.counts[topic] ?? 0} messages, expected ${expectCounts[topic]}`);
    }
  }
  if (expectations) {
    check(expectations.size === 0, `${expectations.size} expected messages were not in the file(s)`);
  }
  console.log(toJson({ ok: true, totals, files: results }));
}

main().catch((error) => {
  console.error(`check_trace: ${error instanceof CheckFailure ? "" : "error: "}${error.message}`);
  process.exit(1);
});
