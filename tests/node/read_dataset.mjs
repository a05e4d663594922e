// Independent check of a whiskerbench dataset with the npm MCAP/CDR readers
// [npm-readers], i.e. code that shares nothing
// with replay/: opens the file with @mcap/core's indexed reader and its
// stream reader (CRCs validated), decodes every message with
// @foxglove/rosmsg2-serialization from the embedded ros2msg schemas and
// checks values that docs/dataset.md promises. Chunks may be zstd- or
// lz4-compressed (decoded by @foxglove/wasm-zstd and @foxglove/wasm-lz4).
// Exits non-zero on failure.
//
// Usage: node read_dataset.mjs <file.mcap> [expected chunk compression: none, zstd or lz4]
//                              [expected /whiskers representation: Spherical or Cartesian]

import { McapStreamReader } from "@mcap/core";
import { parse } from "@foxglove/rosmsg";
import { MessageReader } from "@foxglove/rosmsg2-serialization";
import { readFile } from "node:fs/promises";
import { check, runChecks } from "./checks.mjs";
import { decompressHandlers, openIndexedMcap } from "./indexed_mcap.mjs";

const kNumWhiskers = 64;
const kRm3PeriodNs = 50000000n;  // the RM3 driver's 20 Hz

async function main(path, expectedCompression, expectedRepresentation) {
  // --- Indexed reader: summary, chunk indexes, message indexes.
  const { reader: indexed, close } = await openIndexedMcap(path);
  check(indexed.header.profile === "ros2", `profile is '${indexed.header.profile}', expected 'ros2'`);
  check(indexed.chunkIndexes.length > 0, "no chunk indexes: file is not indexed");
  if (expectedCompression !== undefined) {
    const expected = expectedCompression === "none" ? "" : expectedCompression;
    const other = indexed.chunkIndexes.find((chunk) => chunk.compression !== expected);
    check(other === undefined,
          `chunk at ${other?.chunkStartOffset}: compression '${other?.compression}', expected '${expected}'`);
  }
  check(indexed.statistics !== undefined, "no Statistics record");
  check(indexed.dataSectionCrc !== undefined && indexed.dataSectionCrc !== 0, "DataEnd has no data section CRC");

  const readers = new Map();  // schema id -> MessageReader
  for (const [id, schema] of indexed.schemasById) {
    check(schema.encoding === "ros2msg", `schema ${schema.name}: encoding '${schema.encoding}'`);
    readers.set(id, new MessageReader(parse(new TextDecoder().decode(schema.data), { ros2: true })));
  }

  const byTopic = new Map();  // topic -> { channel, count, first decoded message }
  for (const channel of indexed.channelsById.values()) {
    check(channel.messageEncoding === "cdr", `${channel.topic}: message encoding '${channel.messageEncoding}'`);
    byTopic.set(channel.topic, { channel, count: 0, first: undefined });
  }
  const decodedSchemas = new Set();
  const rm3 = { messages: [], hallByStamp: new Map() };  // /whiskers, and /whiskers/hall on its 50 ms steps
  for await (const message of indexed.readMessages({ validateCrcs: true })) {
    const channel = indexed.channelsById.get(message.channelId);
    const entry = byTopic.get(channel.topic);
    const decoded = readers.get(channel.schemaId).readMessage(message.data);  // every message decodes
    decodedSchemas.add(channel.schemaId);
    if (entry.count === 0) entry.first = decoded;
    entry.count += 1;
    const stamp = BigInt(decoded.header?.stamp?.sec ?? decoded.transforms[0].header.stamp.sec) * 1000000000n +
                  BigInt(decoded.header?.stamp?.nanosec ?? decoded.transforms[0].header.stamp.nanosec);
    if (channel.topic === "/whiskers") rm3.messages.push({ stamp, decoded });
    if (channel.topic === "/whiskers/hall" && stamp % kRm3PeriodNs === 0n) rm3.hallByStamp.set(stamp, decoded);
    check(stamp === message.logTime && message.logTime === message.publishTime,
          `${channel.topic}: header stamp ${stamp}, log_time ${message.logTime}, publish_time ${message.publishTime} differ`);
  }
  check(decodedSchemas.size === indexed.schemasById.size, "some schema has no decoded message");
  for (const [topic, entry] of byTopic) {
    check(entry.count > 0, `${topic}: no messages`);
    const expected = indexed.statistics?.channelMessageCounts.get(entry.channel.id);
    check(BigInt(entry.count) === expected, `${topic}: read ${entry.count} messages, statistics say ${expected}`);
  }

  // --- Stream reader: the same file front to back, chunk CRCs validated.
  const stream = new McapStreamReader({ validateCrcs: true, decompressHandlers });
  stream.append(await readFile(path));
  const streamCounts = new Map();
  for (let record; (record = stream.nextRecord()); ) {
    if (record.type === "Message") {
      streamCounts.set(record.channelId, (streamCounts.get(record.channelId) ?? 0) + 1);
    }
  }
  check(stream.done(), "stream reader did not reach a valid footer");
  for (const { channel, count } of byTopic.values()) {
    check(streamCounts.get(channel.id) === count,
          `${channel.topic}: stream reader saw ${streamCounts.get(channel.id)} messages, indexed ${count}`);
  }

  // --- Values (docs/dataset.md).
  const first = (topic) => {
    const entry = byTopic.get(topic);
    check(entry !== undefined, `missing topic ${topic}`);
    return entry?.first ?? {};
  };
  const odom = first("/odom");
  check(odom.header?.frame_id === "odom" && odom.child_frame_id === "base_link", "/odom frame ids");
  check(odom.twist?.covariance?.[0] === 0.025 && odom.twist?.covariance?.[35] === 0.05, "/odom twist covariance");
  const truth = first("/ground_truth/odom");
  check(truth.header?.frame_id === "world" && truth.child_frame_id === "base_link_gt", "/ground_truth/odom frame ids");
  const imu = first("/imu");
  check(imu.header?.frame_id === "base_link" && imu.orientation_covariance?.[0] === -1, "/imu frame id / REP-145 marker");
  const joints = first("/screws/joint_states");
  check(JSON.stringify(joints.name) === JSON.stringify(["FR", "RR", "RL", "FL"]), "/screws/joint_states names");
  check(joints.position?.length === 4 && joints.velocity?.length === 4, "/screws/joint_states arrays");
  check(first("/screws/command").velocity?.length === 4, "/screws/command velocity");
  const tf = first("/tf");
  check(tf.transforms?.length === 2 && tf.transforms[0].child_frame_id === "base_link", "/tf transforms");
  const tfStatic = first("/tf_static");
  check(tfStatic.transforms?.length === kNumWhiskers, `/tf_static has ${tfStatic.transforms?.length} transforms`);
  check(tfStatic.transforms?.[63]?.child_frame_id === "whisker_63" &&
        tfStatic.transforms?.[0]?.header.frame_id === "base_link", "/tf_static frame ids");
  check(byTopic.get("/tf_static")?.channel.metadata.get("offered_qos_profiles")?.includes("durability: 1"),
        "/tf_static QoS is not transient_local");
  const hall = first("/whiskers/hall");
  for (const axis of ["bx_lsb", "by_lsb", "bz_lsb"]) {
    check(hall[axis]?.length === kNumWhiskers, `/whiskers/hall ${axis} has ${hall[axis]?.length} entries`);
  }
  check(Math.abs(hall.lsb_mt - 0.098) < 1e-6, `/whiskers/hall lsb_mt ${hall.lsb_mt}`);
  const whiskers = first("/whiskers/truth");
  check(whiskers.tip_robot?.length === kNumWhiskers && whiskers.in_contact?.length === kNumWhiskers &&
        whiskers.deflection_x_rad?.length === kNumWhiskers, "/whiskers/truth array sizes");

  // --- Metadata.
  const metadata = [];
  for await (const record of indexed.readMetadata({ name: "whiskerbench" })) metadata.push(record);
  check(metadata.length === 1, `${metadata.length} 'whiskerbench' metadata records, expected 1`);
  const entries = metadata[0]?.metadata ?? new Map();
  for (const key of ["format_version", "seed", "track", "loops", "sensor_rate_hz", "library", "hall_lsb_mT"]) {
    check(entries.has(key), `metadata key '${key}' missing`);
  }
  const layout = JSON.parse(entries.get("whisker_layout") ?? "{}");
  check(layout.whiskers?.length === kNumWhiskers, "metadata whisker_layout does not list 64 whiskers");
  // The representation the run's parameters chose; a dataset without parameters has the driver's default.
  const parameters = JSON.parse(entries.get("parameters") ?? "{}");
  const representation = parameters.rm3_whiskers?.representation ?? "Spherical";
  check(expectedRepresentation === undefined || representation === expectedRepresentation,
        `parameters say the /whiskers representation is '${representation}', expected '${expectedRepresentation}'`);
  checkRm3Whiskers(rm3, representation);

  await close();

  const compressions = [...new Set(indexed.chunkIndexes.map((c) => c.compression || "none"))].join(", ");
  console.log(`${path}: library '${indexed.header.library}', ${indexed.chunkIndexes.length} chunks (${compressions}), ` +
              `${indexed.statistics?.messageCount} messages`);
  for (const [topic, { channel, count }] of byTopic) {
    console.log(`  ${topic.padEnd(22)} ${indexed.schemasById.get(channel.schemaId).name.padEnd(36)} ${count}`);
  }
}

// /whiskers (robominer_msgs/msg/WhiskerArray) as the RM3 driver publishes it (docs/dataset.md): every
// 50 ms, 8 x 8 sensors by row and column, odd rows offset by -0.5, and x, y, z from the raw readings of
// /whiskers/hall at the same stamp in the recorded representation.
function checkRm3Whiskers({ messages, hallByStamp }, representation) {
  check(messages.length > 0, "/whiskers: no messages");
  messages.forEach(({ stamp, decoded }, n) => {
    check(stamp === BigInt(n) * kRm3PeriodNs, `/whiskers message ${n}: stamp ${stamp} ns, expected ${n} x 50 ms`);
    check(decoded.num_mux === 8 && decoded.num_sensors === 8, `/whiskers at ${stamp}: num_mux/num_sensors`);
    check(decoded.representation === representation,
          `/whiskers at ${stamp}: representation '${decoded.representation}', expected '${representation}'`);
    check(decoded.whiskers.length === kNumWhiskers, `/whiskers at ${stamp}: ${decoded.whiskers.length} whiskers`);
    const hall = hallByStamp.get(stamp);
    check(hall !== undefined, `/whiskers at ${stamp}: no /whiskers/hall message at that stamp`);
    decoded.whiskers.forEach((w, i) => {
      const row = Math.floor(i / 8);
      check(w.pos.row_num === row && w.pos.col_num === i % 8 && w.pos.offset_y === (row % 2 === 1 ? -0.5 : 0),
            `/whiskers at ${stamp}: whisker ${i} at row ${w.pos.row_num}, col ${w.pos.col_num}, ` +
            `offset ${w.pos.offset_y}`);
      check(typeof w.has_error === "boolean", `/whiskers at ${stamp}: whisker ${i} has_error is not a bool`);
      if (hall === undefined) return;
      const expected = rm3Values(hall.bx_lsb[i], hall.by_lsb[i], hall.bz_lsb[i], representation);
      // float32 against double: a relative 1e-4 is far above its rounding, far below any slip.
      const close = [w.x, w.y, w.z].every(
          (v, k) => Math.abs(v - expected[k]) <= 1e-4 * Math.max(1, Math.abs(expected[k])));
      check(close, `/whiskers at ${stamp}: whisker ${i} is ${[w.x, w.y, w.z]}, expected ${expected}`);
    });
  });
}

// The driver's x, y, z from raw LSB [rm3-ros: Whiskers_MUX_node.cpp, Tlv493d.cpp]: 0.098 mT per LSB.
function rm3Values(x, y, z, representation) {
  const deg = 180 / Math.PI;
  if (representation === "Spherical") {
    return [Math.atan2(y, x) * deg, Math.atan2(z, Math.hypot(x, y)) * deg, 0.098 * Math.hypot(x, y, z)];
  }
  const sign = z < 0 ? -1 : 1;
  return [sign * x * 0.098, sign * y * 0.098, sign * z * 0.098];
}

const path = process.argv[2];
if (!path) {
  console.error("usage: node read_dataset.mjs <file.mcap> [none|zstd|lz4] [Spherical|Cartesian]");
  process.exit(2);
}
await runChecks(() => main(path, process.argv[3], process.argv[4]));
