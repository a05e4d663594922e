// Independent check of a real-robot bag written by write_rm3_bag.mjs (issue 22) against the dataset it
// was made from: reads the bag back with @mcap/core (the indexed reader for the summary and the
// messages, the stream reader for the records' order in the file; CRCs validated) and decodes every
// message with @foxglove/rosmsg2-serialization from the bag's own schemas. Checks: a ros2-profile MCAP,
// chunked, indexed, with a summary and nothing but the three or four topics with their schema names;
// the counts; the values (WhiskerArray as the dataset's /whiskers, Odometry and Imu as /odom and /imu,
// PoseStamped as /ground_truth/odom's pose at the whisker stamps, all bit for bit); log_time =
// publish_time = header stamp, increasing in the file; and what the hostile kind promises (see
// write_rm3_bag.mjs). Prints what it found and exits non-zero on failure.
//
// Usage: node check_rm3_bag.mjs <dataset.mcap> <bag.mcap> [the options the bag was written with:
//        --whiskers-topic, --odometry-topic, --imu-topic, --truth-topic, --no-truth, --compression, --hostile]

import { McapStreamReader } from "@mcap/core";
import { parse } from "@foxglove/rosmsg";
import { MessageReader } from "@foxglove/rosmsg2-serialization";
import { readFile } from "node:fs/promises";
import { isDeepStrictEqual, parseArgs } from "node:util";
import { check, runChecks } from "./checks.mjs";
import { decompressHandlers, openIndexedMcap } from "./indexed_mcap.mjs";
import { kRm3BagOptions } from "./rm3_bag_options.mjs";

const kHostileKinds = ["none", "error-storm", "missing-sensors", "seven-rows", "unsorted", "wrong-type"];
const kSeparator = `\n${"=".repeat(80)}\nMSG: `;

const stampNs = (header) => BigInt(header.stamp.sec) * 1000000000n + BigInt(header.stamp.nanosec);
const fieldsOf = (text) => JSON.stringify(
    parse(text, { ros2: true }).sort((a, b) => ((a.name ?? "") < (b.name ?? "") ? -1 : 1)));
const rootFields = (text) => parse(text, { ros2: true })[0].definitions.map((d) => `${d.type} ${d.name}`).join(", ");

// Every message of 'path' (of 'topics', or all), decoded, by topic in log-time order, and the reader.
async function readMcap(path, topics) {
  const { reader, close } = await openIndexedMcap(path);
  try {
    const byTopic = new Map();
    const byChannel = new Map();
    for (const channel of reader.channelsById.values()) {
      if (topics !== undefined && !topics.includes(channel.topic)) continue;
      const schema = reader.schemasById.get(channel.schemaId);
      const schemaText = new TextDecoder().decode(schema.data);
      const entry = { channel, schema, schemaText, reader: new MessageReader(parse(schemaText, { ros2: true })),
                      messages: [] };
      byTopic.set(channel.topic, entry);
      byChannel.set(channel.id, entry);
    }
    for await (const message of reader.readMessages({ topics, validateCrcs: true })) {
      const entry = byChannel.get(message.channelId);
      entry.messages.push({ logTime: message.logTime, publishTime: message.publishTime,
                            decoded: entry.reader.readMessage(message.data) });
    }
    return { reader, byTopic };
  } finally {
    await close();
  }
}

// The WhiskerArray the bag should hold for one of the dataset's (write_rm3_bag.mjs, hostile variants).
function expectedWhiskers(kind, message, inStorm) {
  const kept = { "missing-sensors": (w) => w.pos.row_num !== w.pos.col_num, "seven-rows": (w) => w.pos.row_num < 7 };
  const keep = kept[kind] ?? (() => true);
  const flagged = (w) => kind === "error-storm" && inStorm && w.pos.row_num < 5;
  return { ...message,
           num_mux: kind === "seven-rows" ? 7 : message.num_mux,
           whiskers: message.whiskers.filter(keep).map((w) => (flagged(w) ? { ...w, has_error: true } : w)) };
}

async function main({ dataset, bag, topics, compression, hostile }) {
  const source = (await readMcap(dataset, ["/whiskers", "/odom", "/imu", "/ground_truth/odom"])).byTopic;
  for (const topic of ["/whiskers", "/odom", "/imu", "/ground_truth/odom"]) {
    if (!source.has(topic)) throw new Error(`${dataset} has no ${topic}`);
  }
  const { reader, byTopic } = await readMcap(bag);

  // --- Container.
  check(reader.header.profile === "ros2", `profile '${reader.header.profile}', expected 'ros2'`);
  check(reader.chunkIndexes.length > 0, "no chunk indexes: not chunked or not indexed");
  const expectedCompression = compression === "none" ? "" : compression;
  for (const chunk of reader.chunkIndexes) {
    check(chunk.compression === expectedCompression,
          `chunk at ${chunk.chunkStartOffset}: compression '${chunk.compression}', expected '${expectedCompression}'`);
    check(chunk.messageIndexOffsets.size > 0, `chunk at ${chunk.chunkStartOffset} has no message indexes`);
  }
  check(reader.statistics !== undefined, "no Statistics record");
  check(reader.dataSectionCrc !== undefined && reader.dataSectionCrc !== 0, "DataEnd has no data section CRC");
  check(reader.metadataIndexes.length === 0 && reader.statistics?.metadataCount === 0, "the bag has metadata");
  check(reader.attachmentIndexes.length === 0 && reader.statistics?.attachmentCount === 0, "the bag has attachments");

  // --- Topics and schemas.
  const wrongType = hostile === "wrong-type";
  const expected = new Map([
    [topics.whiskers, wrongType ? "std_msgs/msg/String" : "robominer_msgs/msg/WhiskerArray"],
    [topics.odometry, "nav_msgs/msg/Odometry"],
    [topics.imu, "sensor_msgs/msg/Imu"],
  ]);
  if (topics.truth !== undefined) expected.set(topics.truth, "geometry_msgs/msg/PoseStamped");
  check(isDeepStrictEqual([...byTopic.keys()].sort(), [...expected.keys()].sort()),
        `topics ${[...byTopic.keys()].join(", ")}, expected ${[...expected.keys()].join(", ")}`);
  let schemasAsExpected = true;
  for (const [topic, name] of expected) {
    const entry = byTopic.get(topic);
    schemasAsExpected &&=
      check(entry !== undefined, `no topic ${topic}`) &&
      check(entry.schema.name === name, `${topic}: schema '${entry.schema.name}', expected '${name}'`);
    if (entry === undefined) continue;
    check(entry.schema.encoding === "ros2msg", `${topic}: schema encoding '${entry.schema.encoding}'`);
    check(entry.channel.messageEncoding === "cdr", `${topic}: message encoding '${entry.channel.messageEncoding}'`);
    check(entry.channel.metadata.get("offered_qos_profiles")?.startsWith("- history:"),
          `${topic}: no rosbag2 offered_qos_profiles`);
    check(BigInt(entry.messages.length) === reader.statistics?.channelMessageCounts.get(entry.channel.id),
          `${topic}: read ${entry.messages.length} messages, statistics say ` +
          `${reader.statistics?.channelMessageCounts.get(entry.channel.id)}`);
  }
  if (!schemasAsExpected) return;  // the values cannot be compared
  const whiskers = byTopic.get(topics.whiskers);
  const odometry = byTopic.get(topics.odometry);
  const imu = byTopic.get(topics.imu);
  const truth = topics.truth === undefined ? undefined : byTopic.get(topics.truth);
  if (wrongType) {
    check(rootFields(whiskers.schemaText) === "string data",
          `${topics.whiskers}: String fields ${rootFields(whiskers.schemaText)}`);
  } else {
    check(whiskers.schemaText === source.get("/whiskers").schemaText,
          `${topics.whiskers}: WhiskerArray schema text differs from the dataset's`);
  }
  check(fieldsOf(odometry.schemaText) === fieldsOf(source.get("/odom").schemaText),
        `${topics.odometry}: Odometry fields differ from the dataset's`);
  check(fieldsOf(imu.schemaText) === fieldsOf(source.get("/imu").schemaText),
        `${topics.imu}: Imu fields differ from the dataset's`);
  if (truth !== undefined) {
    // Humble's geometry_msgs/msg/PoseStamped.msg text, then its dependencies in rosbag2's order (depth first,
    // sorted), each after the ros2msg separator.
    const dependencies = truth.schemaText.split(kSeparator).slice(1).map((part) => part.split("\n")[0]);
    check(truth.schemaText.startsWith(
            "# A Pose with reference coordinate frame and timestamp\n\nstd_msgs/Header header\nPose pose\n") &&
          isDeepStrictEqual(dependencies, ["geometry_msgs/Pose", "geometry_msgs/Point", "geometry_msgs/Quaternion",
                                           "std_msgs/Header", "builtin_interfaces/Time"]),
          `${topics.truth}: not the ROS 2 Humble PoseStamped definition (dependencies ${dependencies.join(", ")})`);
    check(rootFields(truth.schemaText) === "std_msgs/Header header, geometry_msgs/Pose pose",
          `${topics.truth}: PoseStamped fields ${rootFields(truth.schemaText)}`);
  }

  // --- Stamps: log_time = publish_time = header stamp.
  for (const entry of byTopic.values()) {
    const bad = entry.messages.find(({ logTime, publishTime, decoded }) =>
      logTime !== publishTime || (decoded.header !== undefined && stampNs(decoded.header) !== logTime));
    check(bad === undefined, `${entry.channel.topic}: log_time ${bad?.logTime}, publish_time ${bad?.publishTime} ` +
                             `and header stamp differ`);
  }

  // --- Values.
  const sourceWhiskers = source.get("/whiskers").messages;
  const sourceStamps = sourceWhiskers.map(({ decoded }) => stampNs(decoded.header));
  const sameStream = (entry, sourceTopic) => {
    const from = source.get(sourceTopic).messages;
    check(entry.messages.length === from.length,
          `${entry.channel.topic}: ${entry.messages.length} messages, ${sourceTopic} has ${from.length}`);
    const differs = from.findIndex((m, i) => !isDeepStrictEqual(entry.messages[i]?.decoded, m.decoded));
    check(differs < 0, `${entry.channel.topic}: message ${differs} differs from ${sourceTopic}'s`);
  };
  sameStream(odometry, "/odom");
  sameStream(imu, "/imu");

  check(whiskers.messages.length === sourceWhiskers.length,
        `${topics.whiskers}: ${whiskers.messages.length} messages, /whiskers has ${sourceWhiskers.length}`);
  check(isDeepStrictEqual(whiskers.messages.map((m) => m.logTime), sourceStamps),
        `${topics.whiskers}: log times are not the /whiskers stamps`);
  const middle = sourceStamps[Math.floor((sourceStamps.length - 1) / 2)];
  const inStorm = (stamp) => stamp >= middle - 1000000000n && stamp < middle + 1000000000n;
  const report = {};
  if (wrongType) {
    check(whiskers.messages.every(({ decoded }) => typeof decoded.data === "string" && decoded.data.length > 0),
          `${topics.whiskers}: a String without text`);
  } else {
    const byStamp = new Map(whiskers.messages.map((m) => [m.logTime, m.decoded]));
    const differs = sourceWhiskers.find(({ decoded }) => !isDeepStrictEqual(
        byStamp.get(stampNs(decoded.header)), expectedWhiskers(hostile, decoded, inStorm(stampNs(decoded.header)))));
    check(differs === undefined,
          `${topics.whiskers}: the WhiskerArray at ${differs && stampNs(differs.decoded.header)} ns ` +
          `is not the dataset's` + (hostile === "none" ? "" : ` with ${hostile}`));
    const decoded = whiskers.messages.map((m) => m.decoded);
    report.entries = [...new Set(decoded.map((m) => m.whiskers.length))];
    report.num_mux = [...new Set(decoded.map((m) => m.num_mux))];
    report.num_sensors = [...new Set(decoded.map((m) => m.num_sensors))];
    report.rows = [...new Set(decoded.flatMap((m) => m.whiskers.map((w) => w.pos.row_num)))].sort((a, b) => a - b);
    report.has_error_per_message = Object.fromEntries(
      [...new Set(decoded.map((m) => m.whiskers.filter((w) => w.has_error).length))].sort((a, b) => a - b)
        .map((n) => [n, decoded.filter((m) => m.whiskers.filter((w) => w.has_error).length === n).length]));
  }
  if (truth !== undefined) {
    check(isDeepStrictEqual(truth.messages.map((m) => m.logTime), sourceStamps),
          `${topics.truth}: stamps are not the /whiskers stamps`);
    const truthByStamp = new Map(source.get("/ground_truth/odom").messages.map(
      ({ decoded }) => [stampNs(decoded.header), decoded.pose.pose]));
    const differs = truth.messages.find(({ logTime, decoded }) =>
      decoded.header.frame_id !== "world" || !isDeepStrictEqual(decoded.pose, truthByStamp.get(logTime)));
    check(differs === undefined, `${topics.truth}: the PoseStamped at ${differs?.logTime} ns is not ` +
                                 `/ground_truth/odom's pose in frame 'world'`);
  }

  // --- The records' order in the file (the stream reader; the indexed reader sorts by log time).
  const stream = new McapStreamReader({ validateCrcs: true, decompressHandlers });
  stream.append(await readFile(bag));
  const order = [];  // [channel id, log time] of every message, in file order
  const recordTypes = new Set();
  for (let record; (record = stream.nextRecord()); ) {
    recordTypes.add(record.type);
    if (record.type === "Message") order.push([record.channelId, record.logTime]);
  }
  check(stream.done(), "the stream reader did not reach a valid footer");
  check(!recordTypes.has("Metadata") && !recordTypes.has("Attachment"), "metadata or attachment records");
  // [previous, next] log time at each place where the file goes back in time
  const backwards = (pairs) =>
    pairs.flatMap((p, i) => (i > 0 && p[1] < pairs[i - 1][1] ? [[pairs[i - 1][1], p[1]]] : []));
  for (const entry of byTopic.values()) {
    const steps = backwards(order.filter(([id]) => id === entry.channel.id));
    if (hostile === "unsorted" && entry === whiskers) {
      const k = Math.floor((sourceStamps.length - 1) / 2);
      check(isDeepStrictEqual(steps, [[sourceStamps[k + 1], sourceStamps[k]]]),
            `${entry.channel.topic}: stamps go backwards at ${JSON.stringify(steps.map(String))}, expected once, ` +
            `from ${sourceStamps[k + 1]} to ${sourceStamps[k]}`);
      report.whiskers_backwards = steps.map(([a, b]) => `${a} -> ${b}`);
    } else {
      check(steps.length === 0, `${entry.channel.topic}: stamps go backwards ${steps.length} times in the file`);
    }
  }
  const globalSteps = backwards(order).length;
  check(hostile === "unsorted" ? globalSteps > 0 : globalSteps === 0,
        `log times go backwards ${globalSteps} times across topics in the file`);
  check(order.length === [...byTopic.values()].reduce((n, e) => n + e.messages.length, 0),
        "the stream reader and the indexed reader saw different message counts");

  // --- Hostile kinds, in their own terms.
  if (hostile === "error-storm") {
    const stormStamps = sourceStamps.filter(inStorm);
    report.storm = { messages: stormStamps.length, from_ns: String(stormStamps[0]), to_ns: String(stormStamps.at(-1)) };
    const inside = whiskers.messages.filter((m) => inStorm(m.logTime));
    check(inside.length === stormStamps.length && inside.every((m) => m.decoded.whiskers.filter(
            (w) => w.has_error && w.pos.row_num < 5).length === 40),
          "error-storm: not 40 whiskers (rows 0..4) in error in every message of the 2 s stretch");
    check(stormStamps.at(-1) - stormStamps[0] >= 1900000000n, "error-storm: the stretch is shorter than 2 s");
  }
  if (hostile === "missing-sensors") {
    check(whiskers.messages.every(({ decoded: m }) =>
            m.whiskers.length === 56 && m.num_mux === 8 && m.num_sensors === 8 &&
            m.whiskers.every((w) => w.pos.row_num !== w.pos.col_num)),
          "missing-sensors: not 56 entries without the col == row whiskers, num_mux 8, num_sensors 8");
  }
  if (hostile === "seven-rows") {
    check(whiskers.messages.every(({ decoded: m }) =>
            m.whiskers.length === 56 && m.num_mux === 7 && m.whiskers.every((w) => w.pos.row_num < 7)),
          "seven-rows: not 56 entries of rows 0..6 with num_mux 7");
  }

  console.log(`${bag}: library '${reader.header.library}', ${reader.chunkIndexes.length} chunks ` +
              `(${[...new Set(reader.chunkIndexes.map((c) => c.compression || "none"))].join(", ")}), ` +
              `${reader.statistics?.messageCount} messages, hostile ${hostile}`);
  for (const [topic, entry] of byTopic) {
    console.log(`  ${topic.padEnd(18)} ${entry.schema.name.padEnd(32)} ${entry.messages.length}`);
  }
  console.log(`  whiskers: ${JSON.stringify(report)}`);
}

function parseCommandLine(argv) {
  const { values: given, positionals } = parseArgs({
    args: argv,
    allowPositionals: true,
    options: kRm3BagOptions,
  });
  const values = { ...given, "truth-topic": given["truth-topic"] ?? "/aruco/pose", hostile: given.hostile ?? "none" };
  if (positionals.length !== 2) {
    throw new Error(`expected two paths, <dataset.mcap> <bag.mcap>; got ${positionals.length}`);
  }
  if (!["none", "zstd"].includes(values.compression)) throw new Error(`unknown --compression '${values.compression}'`);
  if (!kHostileKinds.includes(values.hostile)) throw new Error(`unknown --hostile '${values.hostile}'`);
  return {
    dataset: positionals[0],
    bag: positionals[1],
    topics: { whiskers: values["whiskers-topic"], odometry: values["odometry-topic"], imu: values["imu-topic"],
              truth: values["no-truth"] ? undefined : values["truth-topic"] },
    compression: values.compression,
    hostile: values.hostile,
  };
}

let options;
try {
  options = parseCommandLine(process.argv.slice(2));
} catch (error) {
  console.error(`check_rm3_bag: ${error.message}\nusage: node check_rm3_bag.mjs <dataset.mcap> <bag.mcap> ` +
                "[--whiskers-topic T] [--odometry-topic T] [--imu-topic T] [--truth-topic T | --no-truth] " +
                "[--compression none|zstd] [--hostile KIND]");
  process.exit(2);
}
await runChecks(() => main(options));
