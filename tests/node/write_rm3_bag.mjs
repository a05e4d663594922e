// An independent writer of a "real-robot bag" for the bench's real-robot bag replay test (issue 22):
// turns a simulated whiskerbench dataset into the MCAP file the RM3 would record with ROS 2 Humble's
// `ros2 bag record -s mcap` (profile ros2, cdr messages, ros2msg schemas), holding only what the robot
// has: its whisker driver's WhiskerArray, wheel odometry, the IMU and an ArUco ground-truth pose. It
// shares no code with the bench (npm MCAP/CDR packages [npm-readers] only), so the replay is tested on
// a bag that its own writer did not make.
//
// Usage: node write_rm3_bag.mjs <dataset.mcap> <out.mcap> [options]   (options: see kUsage)
// e.g.   node write_rm3_bag.mjs circle_3loop_seed1.mcap rm3.mcap --whiskers-topic /WhiskerStates
// Prints one JSON line (counts per topic, first/last stamp, representation, hostile kind). Exit 2 on
// bad arguments, 1 on an unusable input; writes <out>.partial and renames it, so no half file remains.
// Same input and options, same bytes. check_rm3_bag.mjs verifies a bag against its dataset.
//
// Hostile variants (--hostile KIND), for the replay's error handling; fixed choices, so that tests can
// name what they expect ("the middle WhiskerArray": index (n - 1) / 2 rounded down, of n):
//   error-storm      has_error = true on rows 0..4 (40 of the 64 whiskers: five multiplexers that stop
//                    answering) in every WhiskerArray stamped in [mid - 1 s, mid + 1 s), mid = the stamp
//                    of the middle WhiskerArray; x, y, z unchanged
//   missing-sensors  the 8 whiskers with col_num == row_num (0, 9, 18, ..., 63: one column of every row,
//                    a different one per row) absent from every WhiskerArray: 56 entries, num_mux 8,
//                    num_sensors 8
//   seven-rows       row 7 dropped: num_mux 7, 56 entries (rows 0..6)
//   unsorted         the middle WhiskerArray and the next one swapped in the file, each keeping its
//                    stamp, so the whiskers' stamps go backwards once
//   wrong-type       the whiskers topic carries std_msgs/msg/String (one per WhiskerArray stamp)

import { McapWriter } from "@mcap/core";
import { parse } from "@foxglove/rosmsg";
import { MessageReader, MessageWriter } from "@foxglove/rosmsg2-serialization";
import { closeSync, openSync, renameSync, rmSync, writeSync } from "node:fs";
import { resolve } from "node:path";
import { parseArgs } from "node:util";
import * as zstd from "@foxglove/wasm-zstd";
import { openIndexedMcap } from "./indexed_mcap.mjs";
import { kRm3BagOptions } from "./rm3_bag_options.mjs";

const kUsage = `usage: node write_rm3_bag.mjs <dataset.mcap> <out.mcap> [options]
  --whiskers-topic T   WhiskerArray topic (default /whiskers; the RM3's Gazebo side uses /WhiskerStates)
  --odometry-topic T   nav_msgs/msg/Odometry from /odom (default /odometry/wheels)
  --imu-topic T        sensor_msgs/msg/Imu from /imu (default /imu/data)
  --truth-topic T      geometry_msgs/msg/PoseStamped from /ground_truth/odom at the whisker stamps
                       (default /aruco/pose)
  --no-truth           no ground-truth topic
  --compression C      chunk compression: none or zstd (default zstd)
  --hostile KIND       error-storm, missing-sensors, seven-rows, unsorted or wrong-type`;

const kHostileKinds = ["error-storm", "missing-sensors", "seven-rows", "unsorted", "wrong-type"];
const kStormRows = 5;              // error-storm: rows 0..4, 40 of 64 whiskers
const kStormHalfWidthNs = 1000000000n;

// What Humble's recorder writes for a reliable, volatile publisher's QoS.
const kQos = "- history: 3\n  depth: 0\n  reliability: 1\n  durability: 2\n  deadline:\n    sec: 2147483647\n" +
             "    nsec: 4294967295\n  lifespan:\n    sec: 2147483647\n    nsec: 4294967295\n  liveliness: 1\n" +
             "  liveliness_lease_duration:\n    sec: 2147483647\n    nsec: 4294967295\n" +
             "  avoid_ros_namespace_conventions: false";

// The ROS 2 Humble .msg files verbatim (ros2/common_interfaces 4.2.4, ros2/rcl_interfaces 1.2.1, humble
// branches): a recorded bag embeds these, comments and blank lines included, not the bench's shorter text.
const kHumbleMsgs = {
  "builtin_interfaces/Time": `# This message communicates ROS Time defined here:
# https://design.ros2.org/articles/clock_and_time.html

# The seconds component, valid over all int32 values.
int32 sec

# The nanoseconds component, valid in the range [0, 10e9).
uint32 nanosec
`,
  "geometry_msgs/Point": `# This contains the position of a point in free space
float64 x
float64 y
float64 z
`,
  "geometry_msgs/Pose": `# A representation of pose in free space, composed of position and orientation.

Point position
Quaternion orientation
`,
  "geometry_msgs/PoseStamped": `# A Pose with reference coordinate frame and timestamp

std_msgs/Header header
Pose pose
`,
  "geometry_msgs/PoseWithCovariance": `# This represents a pose in free space with uncertainty.

Pose pose

# Row-major representation of the 6x6 covariance matrix
# The orientation parameters use a fixed-axis representation.
# In order, the parameters are:
# (x, y, z, rotation about X axis, rotation about Y axis, rotation about Z axis)
float64[36] covariance
`,
  "geometry_msgs/Quaternion": `# This represents an orientation in free space in quaternion form.

float64 x 0
float64 y 0
float64 z 0
float64 w 1
`,
  "geometry_msgs/Twist": `# This expresses velocity in free space broken into its linear and angular parts.

Vector3  linear
Vector3  angular
`,
  "geometry_msgs/TwistWithCovariance": `# This expresses velocity in free space with uncertainty.

Twist twist

# Row-major representation of the 6x6 covariance matrix
# The orientation parameters use a fixed-axis representation.
# In order, the parameters are:
# (x, y, z, rotation about X axis, rotation about Y axis, rotation about Z axis)
float64[36] covariance
`,
  "geometry_msgs/Vector3": `# This represents a vector in free space.

# This is semantically different than a point.
# A vector is always anchored at the origin.
# When a transform is applied to a vector, only the rotational component is applied.

float64 x
float64 y
float64 z
`,
  "nav_msgs/Odometry": `# This represents an estimate of a position and velocity in free space.
# The pose in this message should be specified in the coordinate frame given by header.frame_id
# The twist in this message should be specified in the coordinate frame given by the child_frame_id

# Includes the frame id of the pose parent.
std_msgs/Header header

# Frame id the pose points to. The twist is in this coordinate frame.
string child_frame_id

# Estimated pose that is typically relative to a fixed world frame.
geometry_msgs/PoseWithCovariance pose

# Estimated linear and angular velocity relative to child_frame_id.
geometry_msgs/TwistWithCovariance twist
`,
  "sensor_msgs/Imu": `# This is a message to hold data from an IMU (Inertial Measurement Unit)
#
# Accelerations should be in m/s^2 (not in g's), and rotational velocity should be in rad/sec
#
# If the covariance of the measurement is known, it should be filled in (if all you know is the
# variance of each measurement, e.g. from the datasheet, just put those along the diagonal)
# A covariance matrix of all zeros will be interpreted as "covariance unknown", and to use the
# data a covariance will have to be assumed or gotten from some other source
#
# If you have no estimate for one of the data elements (e.g. your IMU doesn't produce an
# orientation estimate), please set element 0 of the associated covariance matrix to -1
# If you are interpreting this message, please check for a value of -1 in the first element of each
# covariance matrix, and disregard the associated estimate.

std_msgs/Header header

geometry_msgs/Quaternion orientation
float64[9] orientation_covariance # Row major about x, y, z axes

geometry_msgs/Vector3 angular_velocity
float64[9] angular_velocity_covariance # Row major about x, y, z axes

geometry_msgs/Vector3 linear_acceleration
float64[9] linear_acceleration_covariance # Row major x, y z
`,
  "std_msgs/Header": `# Standard metadata for higher-level stamped data types.
# This is generally used to communicate timestamped data
# in a particular coordinate frame.

# Two-integer timestamp that is expressed as seconds and nanoseconds.
builtin_interfaces/Time stamp

# Transform frame with which this data is associated.
string frame_id
`,
  "std_msgs/String": `# This was originally provided as an example message.
# It is deprecated as of Foxy
# It is recommended to create your own semantically meaningful message.
# However if you would like to continue using this please use the equivalent in example_msgs.

string data
`,
};

const kPrimitives = new Set(["bool", "byte", "char", "float32", "float64", "int8", "uint8", "int16", "uint16",
                             "int32", "uint32", "int64", "uint64", "string", "wstring"]);

// The complete definition as Humble's rosbag2_storage_mcap builds it (docs/message_definition_encoding.md
// of ros2/rosbag2): the type's own text, then each dependency not yet written, depth first, in sorted
// order, each after "\n" + 80 '=' + "\nMSG: package/Type\n".
function humbleFullText(type) {
  const seen = new Set();
  const append = (name) => {
    const text = kHumbleMsgs[name];
    const packageName = name.split("/")[0];
    const dependencies = new Set();
    for (const line of text.split("\n")) {
      const fieldType = line.replace(/#.*/, "").trim().split(/\s+/)[0].replace(/\[.*$/, "");
      if (fieldType === "" || kPrimitives.has(fieldType)) continue;
      dependencies.add(fieldType.includes("/") ? fieldType : `${packageName}/${fieldType}`);
    }
    let result = text;
    for (const dependency of [...dependencies].sort()) {
      if (seen.has(dependency)) continue;
      seen.add(dependency);
      result += `\n${"=".repeat(80)}\nMSG: ${dependency}\n${append(dependency)}`;
    }
    return result;
  };
  return append(type.replace("/msg/", "/"));
}

// A definition's types and fields, without comments or the order of its dependencies.
const fieldsOf = (text) => JSON.stringify(
    parse(text, { ros2: true }).sort((a, b) => ((a.name ?? "") < (b.name ?? "") ? -1 : 1)));

class UsageError extends Error {}
class InputError extends Error {}  // an unusable input or output file

function parseCommandLine(argv) {
  let parsed;
  try {
    parsed = parseArgs({
      args: argv,
      allowPositionals: true,
      options: kRm3BagOptions,
    });
  } catch (error) {
    throw new UsageError(error.message);
  }
  const { values, positionals } = parsed;
  if (positionals.length !== 2) {
    throw new UsageError(`expected two paths, <dataset.mcap> <out.mcap>; got ${positionals.length}`);
  }
  if (!["none", "zstd"].includes(values.compression)) {
    throw new UsageError(`--compression must be none or zstd, got '${values.compression}'`);
  }
  if (values.hostile !== undefined && !kHostileKinds.includes(values.hostile)) {
    throw new UsageError(`--hostile must be one of ${kHostileKinds.join(", ")}, got '${values.hostile}'`);
  }
  if (values["no-truth"] && values["truth-topic"] !== undefined) {
    throw new UsageError("--no-truth and --truth-topic exclude each other");
  }
  const topics = {
    whiskers: values["whiskers-topic"],
    odometry: values["odometry-topic"],
    imu: values["imu-topic"],
    truth: values["no-truth"] ? undefined : values["truth-topic"] ?? "/aruco/pose",
  };
  const named = Object.values(topics).filter((topic) => topic !== undefined);
  for (const topic of named) {
    if (!/^(\/[A-Za-z_][A-Za-z0-9_]*)+$/.test(topic)) {
      throw new UsageError(`'${topic}' is not an absolute ROS 2 topic name`);
    }
  }
  if (new Set(named).size !== named.length) throw new UsageError(`topics must differ, got ${named.join(", ")}`);
  const [input, output] = positionals;
  if (resolve(input) === resolve(output)) throw new UsageError("the output must not be the input");
  return { input, output, topics, compression: values.compression, hostile: values.hostile ?? "none" };
}

const stampNs = (header) => BigInt(header.stamp.sec) * 1000000000n + BigInt(header.stamp.nanosec);

// The 'wanted' topics (topic -> schema name), decoded: topic -> { schemaText, messages: [{ stamp, decoded }] },
// messages in log-time order.
async function readDataset(path, wanted) {
  let file;
  try {
    file = await openIndexedMcap(path);
  } catch (error) {
    throw new InputError(`cannot read ${path} as an indexed MCAP file: ${error.message}`);
  }
  const { reader } = file;
  try {
    const topics = new Map();
    for (const channel of reader.channelsById.values()) {
      const schemaName = wanted[channel.topic];
      if (schemaName === undefined) continue;
      const schema = reader.schemasById.get(channel.schemaId);
      if (schema?.name !== schemaName || schema.encoding !== "ros2msg" || channel.messageEncoding !== "cdr") {
        throw new InputError(`${path}: ${channel.topic} is '${schema?.name}' (${schema?.encoding}, ` +
                             `${channel.messageEncoding}), expected ${schemaName} (ros2msg, cdr)`);
      }
      const text = new TextDecoder().decode(schema.data);
      topics.set(channel.topic, {
        channelId: channel.id, schemaText: text, messages: [],
        reader: new MessageReader(parse(text, { ros2: true })),
      });
    }
    const missing = Object.keys(wanted).filter((topic) => !topics.has(topic));
    if (missing.length > 0) throw new InputError(`${path} has no ${missing.join(", ")}: not a whiskerbench dataset`);
    const byChannel = new Map([...topics.values()].map((entry) => [entry.channelId, entry]));
    for await (const message of reader.readMessages({ topics: Object.keys(wanted) })) {
      const entry = byChannel.get(message.channelId);
      const decoded = entry.reader.readMessage(message.data);
      entry.messages.push({ stamp: stampNs(decoded.header), decoded });
    }
    for (const [topic, { messages }] of topics) {
      if (messages.length === 0) throw new InputError(`${path}: ${topic} has no messages`);
    }
    return topics;
  } finally {
    await file.close();
  }
}

// The hostile kind's change to one WhiskerArray (returns the message to write).
function applyHostile(kind, message, stamp, stormWindow) {
  switch (kind) {
    case "error-storm":
      if (stamp < stormWindow.from || stamp >= stormWindow.to) return message;
      return { ...message,
               whiskers: message.whiskers.map((w) => (w.pos.row_num < kStormRows ? { ...w, has_error: true } : w)) };
    case "missing-sensors":
      return { ...message, whiskers: message.whiskers.filter((w) => w.pos.col_num !== w.pos.row_num) };
    case "seven-rows":
      return { ...message, num_mux: 7, whiskers: message.whiskers.filter((w) => w.pos.row_num < 7) };
    default:
      return message;
  }
}

// Writes the messages in 'records' order on 'channels' (each gets its channel id and message count).
async function writeBag(fd, compression, channels, records) {
  await zstd.isLoaded;
  let position = 0n;
  const writable = {
    write: async (buffer) => {
      for (let done = 0; done < buffer.byteLength; ) done += writeSync(fd, buffer, done);
      position += BigInt(buffer.byteLength);
    },
    position: () => position,
  };
  const writer = new McapWriter({
    writable,
    startChannelId: 1,  // as rosbag2's MCAP writer numbers them
    compressChunk: compression === "zstd"
      ? (data) => ({ compression: "zstd", compressedData: zstd.compress(data, 3) })
      : undefined,
  });
  await writer.start({ profile: "ros2", library: "whiskerbench tests/node/write_rm3_bag.mjs" });
  for (const c of channels) {
    const schemaId = await writer.registerSchema({
      name: c.schemaName, encoding: "ros2msg", data: new TextEncoder().encode(c.schemaText) });
    c.id = await writer.registerChannel({
      topic: c.topic, schemaId, messageEncoding: "cdr", metadata: new Map([["offered_qos_profiles", kQos]]) });
  }
  for (const { stamp, channel: c, message } of records) {
    await writer.addMessage({
      channelId: c.id, sequence: c.count, logTime: stamp, publishTime: stamp, data: c.writer.writeMessage(message) });
    c.count += 1;
  }
  await writer.end();
}

async function main(options) {
  const { input, output, topics, hostile } = options;
  const wanted = {
    "/whiskers": "robominer_msgs/msg/WhiskerArray",
    "/odom": "nav_msgs/msg/Odometry",
    "/imu": "sensor_msgs/msg/Imu",
  };
  if (topics.truth !== undefined) wanted["/ground_truth/odom"] = "nav_msgs/msg/Odometry";
  const source = await readDataset(input, wanted);
  const whiskers = source.get("/whiskers").messages;
  if (hostile === "unsorted" && whiskers.length < 2) {
    throw new InputError(`${input}: unsorted needs two /whiskers messages`);
  }

  // Output channels, in the fixed order that also breaks ties between equal stamps.
  const wrongType = hostile === "wrong-type";
  const channels = [
    { key: "whiskers", topic: topics.whiskers,
      schemaName: wrongType ? "std_msgs/msg/String" : "robominer_msgs/msg/WhiskerArray",
      // The dataset's WhiskerArray text is the RM3 repository's.
      schemaText: wrongType ? humbleFullText("std_msgs/msg/String") : source.get("/whiskers").schemaText },
    { key: "odometry", topic: topics.odometry, schemaName: "nav_msgs/msg/Odometry" },
    { key: "imu", topic: topics.imu, schemaName: "sensor_msgs/msg/Imu" },
    { key: "truth", topic: topics.truth, schemaName: "geometry_msgs/msg/PoseStamped" },
  ].filter((channel) => channel.topic !== undefined);
  for (const [topic, name] of [["/odom", "nav_msgs/msg/Odometry"], ["/imu", "sensor_msgs/msg/Imu"]]) {
    // Values decoded with the dataset's text are encoded with Humble's: they must have the same fields.
    if (fieldsOf(source.get(topic).schemaText) !== fieldsOf(humbleFullText(name))) {
      throw new InputError(`${input}: ${topic}'s ${name} has other fields than ROS 2 Humble's`);
    }
  }
  for (const channel of channels) {
    channel.schemaText ??= humbleFullText(channel.schemaName);
    channel.writer = new MessageWriter(parse(channel.schemaText, { ros2: true }));
    channel.count = 0;
  }
  const channel = Object.fromEntries(channels.map((c) => [c.key, c]));

  const middle = whiskers[Math.floor((whiskers.length - 1) / 2)].stamp;
  const stormWindow = { from: middle - kStormHalfWidthNs, to: middle + kStormHalfWidthNs };
  const records = [];  // { stamp, rank, channel, message }
  const add = (target, stamp, message) =>
    records.push({ stamp, rank: channels.indexOf(target), channel: target, message });
  for (const { stamp, decoded } of whiskers) {
    add(channel.whiskers, stamp, wrongType
      ? { data: `robominer_msgs/msg/WhiskerArray of ${decoded.whiskers.length} whiskers (${decoded.representation})` }
      : applyHostile(hostile, decoded, stamp, stormWindow));
  }
  for (const { stamp, decoded } of source.get("/odom").messages) add(channel.odometry, stamp, decoded);
  for (const { stamp, decoded } of source.get("/imu").messages) add(channel.imu, stamp, decoded);
  if (channel.truth !== undefined) {
    const truthByStamp = new Map(source.get("/ground_truth/odom").messages.map((m) => [m.stamp, m.decoded]));
    for (const { stamp, decoded } of whiskers) {
      const truth = truthByStamp.get(stamp);
      if (truth === undefined) {
        throw new InputError(`${input}: no /ground_truth/odom at the /whiskers stamp ${stamp} ns`);
      }
      add(channel.truth, stamp, { header: { stamp: decoded.header.stamp, frame_id: "world" }, pose: truth.pose.pose });
    }
  }
  // Array.prototype.sort is stable, so within a topic the dataset's order stays.
  records.sort((a, b) => (a.stamp < b.stamp ? -1 : a.stamp > b.stamp ? 1 : a.rank - b.rank));
  if (hostile === "unsorted") {
    const positions = records.flatMap((r, i) => (r.channel === channel.whiskers ? [i] : []));
    const k = Math.floor((positions.length - 1) / 2);
    const [p, q] = [positions[k], positions[k + 1]];
    [records[p], records[q]] = [records[q], records[p]];
  }

  const partial = `${output}.partial`;
  let fd;
  try {
    fd = openSync(partial, "w");
  } catch (error) {
    throw new InputError(`cannot write ${partial}: ${error.message}`);
  }
  try {
    try {
      await writeBag(fd, options.compression, channels, records);
    } finally {
      closeSync(fd);
    }
    renameSync(partial, output);
  } catch (error) {
    rmSync(partial, { force: true });
    throw error;
  }

  const stamps = records.map((r) => r.stamp);
  const min = stamps.reduce((a, b) => (b < a ? b : a));
  const max = stamps.reduce((a, b) => (b > a ? b : a));
  const representations = [...new Set(whiskers.map(({ decoded }) => decoded.representation))];
  // Stamps are simulated time since the run's start, far below 2^53 ns, so JSON numbers hold them exactly.
  console.log(JSON.stringify({
    output,
    topics: Object.fromEntries(channels.map((c) => [c.topic, c.count])),
    first_stamp_ns: Number(min),
    last_stamp_ns: Number(max),
    representation: representations.join(","),
    hostile,
    compression: options.compression,
  }));
}

try {
  await main(parseCommandLine(process.argv.slice(2)));
} catch (error) {
  if (error instanceof UsageError) {
    console.error(`write_rm3_bag: ${error.message}\n${kUsage}`);
    process.exit(2);
  }
  console.error(`write_rm3_bag: ${error instanceof InputError ? error.message : error?.stack ?? error}`);
  process.exit(1);
}
