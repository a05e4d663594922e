// Independent check of a `whiskerbench export` file with the npm MCAP/CDR readers [npm-readers], code
// that shares nothing with io/ or replay/: decodes every message with @foxglove/rosmsg2-serialization from
// the ros2msg schemas in the file, checks what docs/dataset.md ("Export for ROS 2 SLAM") promises, and
// that the counts are those the export command printed: one sensor_msgs/msg/PointCloud2 per frame of the
// dataset in base_link (x, y, z float32, whisker uint16, little-endian; width 0 without contact), /odom
// equal to the dataset's, /tf odom -> base_link, /tf_static base_link -> whisker_NN of the enabled
// whiskers only, equal to the dataset's. Exits non-zero on failure.
//
// Usage: node read_contacts.mjs <contacts.mcap> <dataset.mcap> <the export command's output.txt>

import { McapStreamReader } from "@mcap/core";
import { parse } from "@foxglove/rosmsg";
import { MessageReader } from "@foxglove/rosmsg2-serialization";
import { createHash } from "node:crypto";
import { readFile } from "node:fs/promises";
import { check, runChecks } from "./checks.mjs";
import { decompressHandlers, openIndexedMcap } from "./indexed_mcap.mjs";

const kTopics = {
  "/whiskers/contacts": "sensor_msgs/msg/PointCloud2",
  "/odom": "nav_msgs/msg/Odometry",
  "/tf": "tf2_msgs/msg/TFMessage",
  "/tf_static": "tf2_msgs/msg/TFMessage",
};
const kFields = [
  { name: "x", offset: 0, datatype: 7, count: 1 },  // FLOAT32
  { name: "y", offset: 4, datatype: 7, count: 1 },
  { name: "z", offset: 8, datatype: 7, count: 1 },
  { name: "whisker", offset: 12, datatype: 4, count: 1 },  // UINT16
];
const kMaxTipDistanceM = 1.5;  // the RM3 is about 0.8 m long, its masts 0.15 m: a tip farther away is garbage


// topic -> [{ logTime, decoded }] in file order, each decoded with its schema in the file.
async function decodeAll(reader, topics) {
  const decoders = new Map();
  for (const [id, schema] of reader.schemasById) {
    check(schema.encoding === "ros2msg", `schema ${schema.name}: encoding '${schema.encoding}'`);
    decoders.set(id, new MessageReader(parse(new TextDecoder().decode(schema.data), { ros2: true })));
  }
  const byTopic = new Map();
  for await (const message of reader.readMessages({ topics, validateCrcs: true })) {
    const channel = reader.channelsById.get(message.channelId);
    const decoded = decoders.get(channel.schemaId).readMessage(message.data);
    if (!byTopic.has(channel.topic)) byTopic.set(channel.topic, []);
    byTopic.get(channel.topic).push({ logTime: message.logTime, publishTime: message.publishTime, decoded });
  }
  return byTopic;
}

// Equal but for rounding: the bench's dataset reader hands a recorded quaternion on as a rotation matrix, and
// the export's quaternion is made again from that matrix.
function near(a, b, tolerance = 1e-12) {
  if (typeof a === "number" && typeof b === "number") return Math.abs(a - b) <= tolerance;
  if (typeof a !== "object" || a === null || typeof b !== "object" || b === null) return a === b;
  const keys = Object.keys(a);
  return keys.length === Object.keys(b).length && keys.every((key) => near(a[key], b[key], tolerance));
}

function stampNs(header) {
  return BigInt(header.stamp.sec) * 1000000000n + BigInt(header.stamp.nanosec);
}

// The export command's own account: frames, points, frames with points, enabled whiskers.
function parseSummary(text) {
  const number = (pattern, what) => {
    const match = text.match(pattern);
    check(match !== null, `the export's output has no ${what} line`);
    return match === null ? NaN : Number(match[1]);
  };
  return {
    frames: number(/^frames +(\d+) PointCloud2/m, "frames"),
    points: number(/^contacts +(\d+) points/m, "contacts"),
    framesWithPoints: number(/^contacts +\d+ points in (\d+) frames/m, "contacts"),
    whiskers: number(/^whiskers +(\d+) enabled/m, "whiskers"),
  };
}

function checkCloud({ logTime, publishTime, decoded: cloud }, enabled) {
  const where = `/whiskers/contacts at ${logTime}`;
  check(stampNs(cloud.header) === logTime && logTime === publishTime, `${where}: header stamp, log and publish time`);
  check(cloud.header.frame_id === "base_link", `${where}: frame_id '${cloud.header.frame_id}'`);
  check(cloud.height === 1 && cloud.point_step === 16 && cloud.row_step === cloud.width * 16,
        `${where}: height ${cloud.height}, point_step ${cloud.point_step}, row_step ${cloud.row_step}`);
  check(cloud.data.length === cloud.row_step * cloud.height, `${where}: ${cloud.data.length} data bytes`);
  check(cloud.is_bigendian === false && cloud.is_dense === true, `${where}: is_bigendian / is_dense`);
  check(JSON.stringify(cloud.fields) === JSON.stringify(kFields), `${where}: fields ${JSON.stringify(cloud.fields)}`);
  const view = new DataView(cloud.data.buffer, cloud.data.byteOffset, cloud.data.byteLength);
  for (let i = 0; i < cloud.width && cloud.data.length === cloud.width * 16; ++i) {
    const at = i * cloud.point_step;
    const [x, y, z] = [0, 4, 8].map((offset) => view.getFloat32(at + offset, true));
    const whisker = view.getUint16(at + 12, true);
    check(enabled.has(whisker), `${where}: point ${i} of whisker ${whisker}, which /tf_static does not enable`);
    check(Math.hypot(x, y, z) < kMaxTipDistanceM, `${where}: point ${i} at (${x}, ${y}, ${z}) m`);
  }
  return cloud.width;
}

// PointField's constants as the file's schema defines them: the datatypes the fields use.
function checkPointFieldConstants(reader) {
  const schema = [...reader.schemasById.values()].find((s) => s.name === "sensor_msgs/msg/PointCloud2");
  const definitions = parse(new TextDecoder().decode(schema?.data ?? new Uint8Array()), { ros2: true });
  const pointField = definitions.find((d) => d.name === "sensor_msgs/PointField");
  const constant = (name) => pointField?.definitions.find((d) => d.isConstant && d.name === name)?.value;
  check(constant("FLOAT32") === 7 && constant("UINT16") === 4,
        `schema PointField: FLOAT32 = ${constant("FLOAT32")}, UINT16 = ${constant("UINT16")}`);
}

// /tf_static against the dataset's mounts, /tf against the export's own /odom; returns the enabled whiskers.
function checkTransforms(byTopic, datasetTopics, summary) {
  const statics = byTopic.get("/tf_static") ?? [];
  check(statics.length === 1, `/tf_static: ${statics.length} messages, expected 1`);
  const transforms = statics[0]?.decoded.transforms ?? [];
  check(transforms.length === summary.whiskers, `/tf_static: ${transforms.length} transforms, ` +
        `the export says ${summary.whiskers} whiskers are enabled`);
  const recorded = new Map(datasetTopics.get("/tf_static")[0].decoded.transforms.map((t) => [t.child_frame_id, t]));
  for (const t of transforms) {
    check(t.header.frame_id === "base_link" && /^whisker_\d\d$/.test(t.child_frame_id),
          `/tf_static: ${t.header.frame_id} -> ${t.child_frame_id}`);
    check(near(t.transform, recorded.get(t.child_frame_id)?.transform),
          `/tf_static: ${t.child_frame_id} is not the dataset's mount`);
  }
  const odomByStamp = new Map((byTopic.get("/odom") ?? []).map(({ logTime, decoded }) => [logTime, decoded]));
  for (const { logTime, decoded } of byTopic.get("/tf") ?? []) {
    const [t] = decoded.transforms;
    const odom = odomByStamp.get(logTime);
    check(decoded.transforms.length === 1 && t.header.frame_id === "odom" && t.child_frame_id === "base_link",
          `/tf at ${logTime}: expected the one transform odom -> base_link`);
    check(JSON.stringify(t.transform.translation) === JSON.stringify(odom?.pose.pose.position) &&
          JSON.stringify(t.transform.rotation) === JSON.stringify(odom?.pose.pose.orientation),
          `/tf at ${logTime}: not the pose of /odom`);
  }
  return new Set(transforms.map((t) => Number(t.child_frame_id.slice("whisker_".length))));
}

async function main(contactsPath, datasetPath, summaryPath) {
  const summary = parseSummary(await readFile(summaryPath, "utf8"));
  const { reader, close } = await openIndexedMcap(contactsPath);
  check(reader.header.profile === "ros2", `profile '${reader.header.profile}'`);
  check(reader.header.library.startsWith("whiskerbench "), `library '${reader.header.library}'`);
  check(reader.chunkIndexes.length > 0 && reader.statistics !== undefined, "the file is not indexed");
  const topics = new Map([...reader.channelsById.values()].map((c) => [c.topic, c]));
  check(JSON.stringify([...topics.keys()].sort()) === JSON.stringify(Object.keys(kTopics).sort()),
        `topics ${[...topics.keys()]}`);
  for (const [topic, type] of Object.entries(kTopics)) {
    const schema = reader.schemasById.get(topics.get(topic)?.schemaId);
    check(schema?.name === type && topics.get(topic)?.messageEncoding === "cdr", `${topic}: ${schema?.name}`);
  }
  checkPointFieldConstants(reader);
  const byTopic = await decodeAll(reader);

  const dataset = await openIndexedMcap(datasetPath);
  const datasetTopics = await decodeAll(dataset.reader, ["/odom", "/tf_static"]);
  const datasetOdom = datasetTopics.get("/odom");
  const recordedOdom = new Map(datasetOdom.map(({ logTime, decoded }) => [logTime, decoded]));
  const odom = byTopic.get("/odom") ?? [];
  check(odom.length === datasetOdom.length, `/odom: ${odom.length} messages, the dataset has ${datasetOdom.length}`);
  for (const { logTime, decoded } of odom) {
    check(near(decoded, recordedOdom.get(logTime)), `/odom at ${logTime}: not the dataset's`);
  }

  const enabled = checkTransforms(byTopic, datasetTopics, summary);
  const clouds = byTopic.get("/whiskers/contacts") ?? [];
  const widths = clouds.map((cloud) => checkCloud(cloud, enabled));
  const points = widths.reduce((a, b) => a + b, 0);
  check(clouds.length === summary.frames && clouds.length === datasetOdom.length,
        `${clouds.length} clouds; the export says ${summary.frames} frames, the dataset has ${datasetOdom.length}`);
  check(points === summary.points, `${points} points in the clouds, the export says ${summary.points}`);
  check(widths.filter((w) => w > 0).length === summary.framesWithPoints,
        `${widths.filter((w) => w > 0).length} clouds with points, the export says ${summary.framesWithPoints}`);
  check(widths.includes(0), "no cloud of width 0: a frame without contact must still get its message");
  check(points > 0, "no contact in the whole export: the check would prove nothing");

  const metadata = [];
  for await (const record of reader.readMetadata({ name: "whiskerbench_export" })) metadata.push(record.metadata);
  const entries = metadata[0] ?? new Map();
  check(metadata.length === 1, `${metadata.length} 'whiskerbench_export' metadata records`);
  check(entries.get("whiskers") === [...enabled].sort((a, b) => a - b).join(","),
        `metadata whiskers '${entries.get("whiskers")}' are not those of /tf_static`);
  const sha256 = createHash("sha256").update(await readFile(datasetPath)).digest("hex");
  check(entries.get("dataset_sha256") === sha256, `metadata dataset_sha256 '${entries.get("dataset_sha256")}'`);

  // The same file front to back, chunk CRCs validated, the same message counts.
  const stream = new McapStreamReader({ validateCrcs: true, decompressHandlers });
  stream.append(await readFile(contactsPath));
  let streamed = 0;
  for (let record; (record = stream.nextRecord()); ) streamed += record.type === "Message" ? 1 : 0;
  check(stream.done() && BigInt(streamed) === reader.statistics?.messageCount,
        `stream reader: ${streamed} messages, statistics say ${reader.statistics?.messageCount}`);
  await Promise.all([close(), dataset.close()]);
  console.log(`${contactsPath}: ${clouds.length} clouds, ${points} points of ${enabled.size} whiskers, ` +
              `${odom.length} /odom, ${byTopic.get("/tf")?.length} /tf`);
}

const [contactsPath, datasetPath, summaryPath] = process.argv.slice(2);
if (!summaryPath) {
  console.error("usage: node read_contacts.mjs <contacts.mcap> <dataset.mcap> <the export command's output.txt>");
  process.exit(2);
}
await runChecks(() => main(contactsPath, datasetPath, summaryPath));
