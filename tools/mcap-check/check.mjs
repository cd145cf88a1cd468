// node check.mjs FILE.mcap EXPECTED.json: reads a natlm MCAP file with @mcap/core's stream reader,
// decodes every message with its channel's omgidl schema (@foxglove/omgidl-parser and
// -serialization), and compares with EXPECTED.json:
//   { "counts": { "<topic> <player>": N, ... },
//     "messages": [ { "topic": T, "player": P, "index": I, "fields": { name: value, ... } }, ... ] }
// where index is the message's position within its topic and player, and each listed field (a
// number, or an array of numbers, compared within 1e-6) must equal the decoded one. Prints a JSON
// summary; exit 0 if everything matched, 1 otherwise.
import { readFileSync } from "node:fs";
import { McapStreamReader } from "@mcap/core";
import { parseIDL } from "@foxglove/omgidl-parser";
import { MessageReader } from "@foxglove/omgidl-serialization";

const [file, expectedFile] = process.argv.slice(2);
if (!file || !expectedFile) {
  console.error("usage: node check.mjs FILE.mcap EXPECTED.json");
  process.exit(2);
}
const expected = JSON.parse(readFileSync(expectedFile, "utf8"));
const reader = new McapStreamReader({ validateCrcs: true });
reader.append(new Uint8Array(readFileSync(file)));

const schemas = new Map();
const channels = new Map();
const decoded = new Map(); // "<topic> <player>" -> [message, ...]
const records = {};
let footer = false;
for (let rec; (rec = reader.nextRecord()); ) {
  records[rec.type] = (records[rec.type] ?? 0) + 1;
  if (rec.type === "Schema") {
    if (rec.encoding !== "omgidl") throw new Error(`schema ${rec.name}: encoding ${rec.encoding}`);
    const text = new TextDecoder().decode(rec.data);
    schemas.set(rec.id, new MessageReader(rec.name, parseIDL(text)));
  } else if (rec.type === "Channel") {
    if (rec.messageEncoding !== "cdr") throw new Error(`channel ${rec.topic}: encoding ${rec.messageEncoding}`);
    channels.set(rec.id, { ...rec, reader: schemas.get(rec.schemaId) });
  } else if (rec.type === "Message") {
    const ch = channels.get(rec.channelId);
    const msg = ch.reader.readMessage(rec.data);
    if (String(msg.player) !== ch.metadata.get("player")) throw new Error(`${ch.topic}: player key and metadata differ`);
    const key = `${ch.topic} ${msg.player}`;
    if (!decoded.has(key)) decoded.set(key, []);
    decoded.get(key).push({ msg, logTime: rec.logTime, publishTime: rec.publishTime });
  } else if (rec.type === "Footer") {
    footer = true;
  }
}
if (!reader.done()) throw new Error("the reader did not reach the end of the file");

const problems = [];
const counts = {};
for (const [k, v] of decoded) counts[k] = v.length;
for (const [k, n] of Object.entries(expected.counts ?? {}))
  if ((counts[k] ?? 0) !== n) problems.push(`${k}: ${counts[k] ?? 0} messages, expected ${n}`);
for (const k of Object.keys(counts))
  if (expected.counts && !(k in expected.counts)) problems.push(`${k}: ${counts[k]} unexpected messages`);

const near = (a, b) => Math.abs(Number(a) - Number(b)) <= 1e-6 * Math.max(1, Math.abs(Number(b)));
let compared = 0;
for (const e of expected.messages ?? []) {
  const got = decoded.get(`${e.topic} ${e.player}`)?.[e.index];
  if (!got) {
    problems.push(`${e.topic} ${e.player} #${e.index}: missing`);
    continue;
  }
  if (got.logTime <= 0n || got.publishTime <= 0n) problems.push(`${e.topic} ${e.player} #${e.index}: times not set`);
  for (const [name, want] of Object.entries(e.fields)) {
    const have = got.msg[name];
    const ok = Array.isArray(want)
      ? have != null && have.length === want.length && want.every((w, i) => near(have[i], w))
      : near(have, want);
    compared++;
    if (!ok) problems.push(`${e.topic} ${e.player} #${e.index}: ${name} = ${JSON.stringify(Array.from(have ?? []).slice(0, 8))}, expected ${JSON.stringify(want).slice(0, 80)}`);
  }
}
console.log(JSON.stringify({ file, footer, records, counts, fields_compared: compared, problems: problems.slice(0, 20) }));
process.exit(problems.length === 0 && footer ? 0 : 1);
