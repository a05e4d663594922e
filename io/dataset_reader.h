#pragma once

// Reads a dataset written by DatasetWriter (docs/dataset.md) back as
// SimFrames, validating what it reads, so a replay never runs on a file that
// is not a complete whiskerbench dataset.
//
// Memory stays bounded by one MCAP chunk plus one frame: McapReader validates
// the container in one pass without keeping payloads, and ForEachFrame()
// re-reads the data section chunk by chunk (McapReader::ForEachMessage),
// assembling one frame at a time from the per-frame topics at one stamp.
// Hence a callback API rather than a pull-style Next(): ForEachMessage
// cannot be paused between messages.
//
// Round trip: DatasetWriter then DatasetReader gives back every SimFrame
// field bit-equal, except
//   - rotations (T_world_robot, T_odom_robot, mount rotations): stored as
//     unit quaternions, restored as that quaternion's rotation matrix (not
//     re-normalised), i.e. the written matrix to within a few ulp;
//   - deflection_rad: stored as float32, restored as the float's exact value
//     (relative error <= 2^-24 of the written double).
//
// Errors are std::runtime_error
//   "DatasetReader: '<file>': <what>: expected <what>"                 (header)
//   "DatasetReader: '<file>': <what>, at stamp <t> ns (topic <name>): expected <what>"
// except container errors, which McapReader reports with the file name.

#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <string>

#include "io/mcap_reader.h"
#include "robot_model/sim_frame.h"
#include "whisker_model/whisker_layout.h"

namespace wb {

// The "whiskerbench" metadata record (docs/dataset.md), parsed and checked.
struct DatasetHeader {
  int format_version = 0;  // only 1 exists
  uint64_t seed = 0;
  std::string track;
  int loops = 0;
  double sensor_rate_hz = 0;
  std::string library;  // writer name and version
  float hall_lsb_mT = 0;
  std::array<WhiskerMount, kNumWhiskers> mounts{};
  // Metadata "parameters" (the simulation options as JSON; checked to be a
  // JSON object), "" if the writer recorded none.
  std::string parameters_json;
  // The remaining provenance entries (DatasetInfo::metadata without "parameters").
  std::map<std::string, std::string> metadata;
};

class DatasetReader {
 public:
  // Opens and validates the container (McapReader), the header and the
  // channels: every documented topic exactly once, with its schema name,
  // ros2msg schema and cdr encoding. Other topics are ignored. Throws
  // std::runtime_error.
  explicit DatasetReader(const std::string& path);

  const DatasetHeader& header() const { return header_; }

  // Calls 'on_frame' for each frame in time order and returns the number of
  // frames. Before a frame is passed on, checks: each per-frame topic exactly
  // once at its stamp, stamps strictly increasing, header stamps equal to
  // log_time and publish_time, the documented frame ids and joint names,
  // array lengths (4 screws, 64 whiskers), finite values, unit quaternions,
  // Hall readings in the int12 range [-2048, 2047], lsb_mt equal to the
  // header's; /tf_static once, at the first frame's stamp, equal to the
  // header's whisker layout. An error mid-file throws after the earlier
  // frames have been passed on. Each call reads the file again.
  uint64_t ForEachFrame(const std::function<void(const SimFrame&)>& on_frame) const;

 private:
  McapReader mcap_;
  DatasetHeader header_;
  std::map<uint16_t, int> topic_of_channel_;  // channel id -> index into the topic table
};

}  // namespace wb
