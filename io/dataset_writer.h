#pragma once

// Writes a simulated run as one MCAP file (ROS 2 profile, CDR messages,
// ros2msg schemas embedded, chunked and indexed) that Foxglove, `ros2 bag`
// and the bench's replay harness can open. Topics, frames, units and
// metadata keys: docs/dataset.md.
//
// The file is written to a temporary name next to the final path and only
// renamed into place by Close(), so a crashed or interrupted run never leaves
// a truncated dataset under the final name. Same DatasetInfo and frames give
// byte-identical files.

#include <array>
#include <cstdint>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "io/mcap_writer.h"
#include "io/rm3_whiskers.h"
#include "robot_model/sim_frame.h"
#include "whisker_model/whisker_layout.h"

namespace wb {

// What a dataset records about its own provenance (MCAP Metadata record
// "whiskerbench", docs/dataset.md).
struct DatasetInfo {
  uint64_t seed = 0;            // simulation RNG seed
  std::string track;            // track name
  int loops = 0;                // number of track loops driven
  double sensor_rate_hz = 100;  // SimFrame rate
  std::array<WhiskerMount, kNumWhiskers>
      mounts{};                // whisker geometry, also published on /tf_static
  float hall_lsb_mT = 0.098f;  // TLV493D field per LSB (12-bit readout)
  // Of the RM3 driver's /whiskers: its default [rm3-ros: robominer_drivers/src/Whiskers_MUX_node.cpp, main()].
  Rm3Representation rm3_representation = Rm3Representation::kSpherical;
  std::string library;         // writer name and version, e.g. "whiskerbench 0.1.0"; required
  // Further provenance (parameters, git revision...). Keys must not clash
  // with the keys the writer sets itself (docs/dataset.md).
  std::map<std::string, std::string> metadata;
};

class DatasetWriter {
 public:
  // Creates '<final_path>.partial-<pid>' and writes the header, schemas,
  // channels and the metadata record. Throws std::runtime_error
  // ("cannot create '<path>': <reason>") if the file cannot be created, or
  // if 'info' is invalid (a sensor rate off the RM3 driver's 50 ms steps among them,
  // Rm3WhiskersRateIsValid). 'compression' is the chunk compression of
  // McapWriterOptions ("zstd", "lz4" or "" for none; the writer's default
  // unless given): it changes the file's bytes, never what it holds.
  DatasetWriter(const std::string& final_path, const DatasetInfo& info,
                const std::string& compression = McapWriterOptions().compression);
  // Without a successful Close() the temporary file is removed and the final
  // path is left untouched.
  ~DatasetWriter();
  DatasetWriter(const DatasetWriter&) = delete;
  DatasetWriter& operator=(const DatasetWriter&) = delete;

  // Records one frame on every topic; /tf_static goes out with the first
  // frame, /whiskers with the frames on multiples of 50 ms. Stamps must be >= 0
  // and non-decreasing.
  void Write(const SimFrame& frame);

  // Finishes the MCAP file, checks that every byte reached the disk and
  // atomically renames the temporary file to the final path.
  void Close();

  const std::string& final_path() const { return final_path_; }
  const std::string& temp_path() const { return temp_path_; }

 private:
  uint16_t AddTopic(const std::string& topic, std::string_view type_name, const std::string& qos);
  template <typename Msg>
  void Publish(uint16_t channel_id, int64_t stamp_ns, const Msg& msg);
  void WriteMetadata();
  void WriteStaticTransforms(int64_t stamp_ns);

  struct Channels {
    uint16_t ground_truth_odom = 0, odom = 0, imu = 0, screw_joint_states = 0, screw_command = 0,
             tf = 0, tf_static = 0, hall = 0, truth = 0, rm3_whiskers = 0;
  };

  std::string final_path_;
  std::string temp_path_;
  DatasetInfo info_;
  std::ofstream file_;
  std::unique_ptr<McapWriter> mcap_;
  std::map<std::string, uint16_t, std::less<>> schema_ids_;  // type name -> schema id
  Channels channels_;
  Rm3WhiskerArrayBuilder rm3_whiskers_;
  std::map<uint16_t, uint32_t> next_sequence_;  // channel -> Message sequence number
  std::optional<int64_t> last_stamp_ns_;
  bool closed_ = false;
};

}  // namespace wb
