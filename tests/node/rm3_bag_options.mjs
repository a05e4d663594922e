// The command-line options of write_rm3_bag.mjs, which check_rm3_bag.mjs takes too (to know what the
// bag was written with), for node:util parseArgs. --truth-topic and --hostile have no default here, so
// that a writer can tell "not given" (their defaults: /aruco/pose and none).
export const kRm3BagOptions = {
  "whiskers-topic": { type: "string", default: "/whiskers" },
  "odometry-topic": { type: "string", default: "/odometry/wheels" },
  "imu-topic": { type: "string", default: "/imu/data" },
  "truth-topic": { type: "string" },
  "no-truth": { type: "boolean", default: false },
  "compression": { type: "string", default: "zstd" },
  "hostile": { type: "string" },
};
