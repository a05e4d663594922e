// DatasetReader: what DatasetWriter writes comes back field by field, and
// files that are not complete, consistent datasets are rejected with errors
// naming the file, stamp and topic.

#include "io/dataset_reader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <vector>

#include "io/dataset_writer.h"
#include "io/mcap_writer.h"
#include "io/ros_messages.h"
#include "tests/io/synthetic_dataset.h"
#include "tests/common/per_test_directory.h"

namespace wb {
namespace {

namespace fs = std::filesystem;
using testing::kSyntheticFramePeriodNs;
using testing::MakeSyntheticDatasetInfo;
using testing::MakeSyntheticFrame;

// The rotation as a dataset stores it: DatasetWriter's normalised quaternion,
// back as a matrix (its w >= 0 sign flip does not change the matrix: every
// element is a product of two components).
Eigen::Matrix3d StoredRotation(const Eigen::Matrix3d& R) {
  Eigen::Quaterniond q(R);
  q.normalize();
  return q.toRotationMatrix();
}

void ExpectSameIsometry(const Eigen::Isometry3d& written, const Eigen::Isometry3d& read,
                        const std::string& what) {
  EXPECT_EQ(read.translation(), written.translation()) << what;
  EXPECT_EQ(read.linear(), StoredRotation(written.linear())) << what;
  EXPECT_TRUE(read.linear().isApprox(written.linear(), 1e-15)) << what;
}

void ExpectSameFrame(const SimFrame& written, const SimFrame& read) {
  const std::string at = "frame at " + std::to_string(written.stamp_ns) + " ns";
  EXPECT_EQ(read.stamp_ns, written.stamp_ns);
  ExpectSameIsometry(written.T_world_robot, read.T_world_robot, at + " T_world_robot");
  EXPECT_EQ(read.v_robot_mps, written.v_robot_mps) << at;
  EXPECT_EQ(read.w_robot_radps, written.w_robot_radps) << at;
  ExpectSameIsometry(written.T_odom_robot, read.T_odom_robot, at + " T_odom_robot");
  EXPECT_EQ(read.odom_v_robot_mps, written.odom_v_robot_mps) << at;
  EXPECT_EQ(read.odom_w_robot_radps, written.odom_w_robot_radps) << at;
  EXPECT_EQ(read.gyro_radps, written.gyro_radps) << at;
  EXPECT_EQ(read.accel_mps2, written.accel_mps2) << at;
  EXPECT_EQ(read.screw_cmd_radps, written.screw_cmd_radps) << at;
  EXPECT_EQ(read.screw_meas_radps, written.screw_meas_radps) << at;
  EXPECT_EQ(read.screw_angle_rad, written.screw_angle_rad) << at;
  EXPECT_EQ(read.hall_lsb, written.hall_lsb) << at;
  EXPECT_EQ(read.tip_robot_m, written.tip_robot_m) << at;
  for (int i = 0; i < kNumWhiskers; ++i) {
    // float32 in the file: exactly the float nearest to the written double.
    EXPECT_EQ(read.deflection_rad[i].x(), static_cast<float>(written.deflection_rad[i].x())) << at;
    EXPECT_EQ(read.deflection_rad[i].y(), static_cast<float>(written.deflection_rad[i].y())) << at;
  }
  EXPECT_EQ(read.in_contact, written.in_contact) << at;
}

// An MCAP file's records, to write edited copies of a valid dataset.
struct Recording {
  std::map<uint16_t, McapSchema> schemas;
  std::map<uint16_t, McapChannel> channels;
  std::vector<McapMetadata> metadata;
  std::vector<McapMessage> messages;

  static Recording Load(const fs::path& path) {
    const McapReader reader(path.string());
    Recording r{reader.schemas(), reader.channels(), reader.metadata(), {}};
    reader.ForEachMessage([&](const McapMessage& m) { r.messages.push_back(m); });
    return r;
  }

  // Messages of channels removed from 'channels' are left out.
  void Save(const fs::path& path) const {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    McapWriter writer(out, McapWriterOptions{"ros2", "dataset_reader_test"});
    std::map<uint16_t, uint16_t> schema_ids, channel_ids;  // old id -> new id
    for (const auto& [id, s] : schemas)
      schema_ids[id] = writer.AddSchema(s.name, s.encoding, s.data);
    for (const auto& [id, c] : channels) {
      channel_ids[id] =
          writer.AddChannel(schema_ids.at(c.schema_id), c.topic, c.message_encoding, c.metadata);
    }
    for (const McapMetadata& m : metadata) writer.AddMetadata(m.name, m.entries);
    for (const McapMessage& m : messages) {
      const auto id = channel_ids.find(m.channel_id);
      if (id != channel_ids.end())
        writer.Write(id->second, m.sequence, m.log_time_ns, m.publish_time_ns, m.data);
    }
    writer.Finish();
  }

  uint16_t ChannelId(const std::string& topic) const {
    for (const auto& [id, c] : channels)
      if (c.topic == topic) return id;
    throw std::runtime_error("no channel " + topic);
  }

  // The message of 'topic' at frame 'k'.
  McapMessage& At(const std::string& topic, int k) {
    const uint16_t id = ChannelId(topic);
    for (McapMessage& m : messages)
      if (m.channel_id == id && m.log_time_ns == uint64_t(k) * kSyntheticFramePeriodNs) return m;
    throw std::runtime_error("no message " + topic + " at frame " + std::to_string(k));
  }

  // Decodes, edits and re-encodes the message of 'topic' at frame 'k'.
  template <typename Msg, typename Fn>
  void Edit(const std::string& topic, int k, Fn edit) {
    McapMessage& m = At(topic, k);
    auto msg = ros::DeserializeMessage<Msg>(m.data);
    edit(msg);
    m.data = ros::SerializeMessage(msg);
  }

  std::map<std::string, std::string>& WhiskerbenchMetadata() {
    for (McapMetadata& m : metadata)
      if (m.name == "whiskerbench") return m.entries;
    throw std::runtime_error("no whiskerbench metadata");
  }
};

class DatasetReaderTest : public PerTestDirectoryTest {
 protected:

  // Writes 'frames' with DatasetWriter and returns the path.
  fs::path WriteDataset(const std::vector<SimFrame>& frames,
                        const DatasetInfo& info = MakeSyntheticDatasetInfo(),
                        const std::string& name = "run.mcap") const {
    const fs::path path = dir_ / name;
    DatasetWriter writer(path.string(), info);
    for (const SimFrame& f : frames) writer.Write(f);
    writer.Close();
    return path;
  }

  static std::vector<SimFrame> SyntheticFrames(int count) {
    std::vector<SimFrame> frames;
    for (int k = 0; k < count; ++k) frames.push_back(MakeSyntheticFrame(k));
    return frames;
  }

  // A valid 5-frame dataset as an editable Recording.
  Recording ValidRecording() const { return Recording::Load(WriteDataset(SyntheticFrames(5))); }

  fs::path Save(const Recording& recording) const {
    const fs::path path = dir_ / "edited.mcap";
    recording.Save(path);
    return path;
  }

  // Opens and reads 'path' to the end; returns the error message ("" if none).
  static std::string ReadError(const fs::path& path) {
    try {
      DatasetReader(path.string()).ForEachFrame([](const SimFrame&) {});
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "";
  }

  // What reading `recording`, saved, fails with after "DatasetReader: '<its path>': ".
  std::string SavedReadError(const Recording& recording) const {
    const fs::path path = Save(recording);
    const std::string where = "DatasetReader: '" + path.string() + "': ";
    const std::string error = ReadError(path);
    EXPECT_EQ(error.substr(0, where.size()), where);
    return error.substr(std::min(where.size(), error.size()));
  }
};

#define EXPECT_CONTAINS(text, part) \
  EXPECT_NE(std::string(text).find(part), std::string::npos) << "in: " << (text)

TEST_F(DatasetReaderTest, GivesBackTheHeaderTheWriterRecorded) {
  const DatasetInfo info = MakeSyntheticDatasetInfo();
  const DatasetReader reader(WriteDataset(SyntheticFrames(1)).string());
  const DatasetHeader& h = reader.header();
  EXPECT_EQ(h.format_version, 1);
  EXPECT_EQ(h.seed, info.seed);
  EXPECT_EQ(h.track, info.track);
  EXPECT_EQ(h.loops, info.loops);
  EXPECT_EQ(h.sensor_rate_hz, info.sensor_rate_hz);
  EXPECT_EQ(h.library, info.library);
  EXPECT_EQ(h.hall_lsb_mT, info.hall_lsb_mT);
  EXPECT_EQ(h.metadata, info.metadata);
  EXPECT_EQ(h.parameters_json, "");
  for (int i = 0; i < kNumWhiskers; ++i) {
    ExpectSameIsometry(info.mounts[i].T_robot_whisker, h.mounts[i].T_robot_whisker,
                       "mount " + std::to_string(i));
    EXPECT_EQ(h.mounts[i].mast_length_m, info.mounts[i].mast_length_m);
  }
}

TEST_F(DatasetReaderTest, KeepsTheParametersJsonApartFromTheOtherMetadata) {
  DatasetInfo info = MakeSyntheticDatasetInfo();
  info.metadata["parameters"] = R"({"seed":42,"track":{"name":"line"}})";
  const DatasetReader reader(WriteDataset(SyntheticFrames(1), info).string());
  EXPECT_EQ(reader.header().parameters_json, info.metadata["parameters"]);
  info.metadata.erase("parameters");
  EXPECT_EQ(reader.header().metadata, info.metadata);
}

TEST_F(DatasetReaderTest, GivesBackEveryFrameFieldByFieldAcrossChunks) {
  const std::vector<SimFrame> written = SyntheticFrames(250);  // several 1 MiB chunks
  const DatasetReader reader(WriteDataset(written).string());
  std::vector<SimFrame> read;
  EXPECT_EQ(reader.ForEachFrame([&](const SimFrame& f) { read.push_back(f); }), written.size());
  ASSERT_EQ(read.size(), written.size());
  for (size_t k = 0; k < written.size(); ++k) ExpectSameFrame(written[k], read[k]);
}

TEST_F(DatasetReaderTest, Streams2000FramesInTimeOrderAndCanReadAgain) {
  // Memory stays at one chunk plus one frame by design (dataset_reader.h);
  // this checks that a long file streams completely, in order, twice.
  constexpr int kFrames = 2000;
  const fs::path path = dir_ / "long.mcap";
  {
    DatasetWriter writer(path.string(), MakeSyntheticDatasetInfo());
    for (int k = 0; k < kFrames; ++k) writer.Write(MakeSyntheticFrame(k));
    writer.Close();
  }
  const DatasetReader reader(path.string());
  for (int pass = 0; pass < 2; ++pass) {
    int64_t expected_stamp = 0;
    SimFrame last;
    const uint64_t count = reader.ForEachFrame([&](const SimFrame& f) {
      EXPECT_EQ(f.stamp_ns, expected_stamp);
      expected_stamp += kSyntheticFramePeriodNs;
      last = f;
    });
    EXPECT_EQ(count, uint64_t{kFrames});
    ExpectSameFrame(MakeSyntheticFrame(kFrames - 1), last);
  }
}

TEST_F(DatasetReaderTest, RejectsAFileWithoutAnImuTopic) {
  Recording r = ValidRecording();
  r.channels.erase(r.ChannelId("/imu"));
  EXPECT_EQ(SavedReadError(r),
            "no channel on topic /imu: expected a channel with schema "
            "sensor_msgs/msg/Imu (ros2msg) and cdr messages");
}

TEST_F(DatasetReaderTest, RejectsATopicWithAnotherSchema) {
  Recording r = ValidRecording();
  r.schemas.at(r.channels.at(r.ChannelId("/imu")).schema_id).name = "sensor_msgs/msg/MagneticField";
  const std::string error = ReadError(Save(r));
  EXPECT_CONTAINS(error, "topic /imu has schema \"sensor_msgs/msg/MagneticField\"");
  EXPECT_CONTAINS(error, "expected a channel with schema sensor_msgs/msg/Imu");
}

TEST_F(DatasetReaderTest, RejectsAFrameLackingOneMessage) {
  Recording r = ValidRecording();
  const McapMessage& imu = r.At("/imu", 2);
  r.messages.erase(r.messages.begin() + (&imu - r.messages.data()));
  const fs::path path = Save(r);
  uint64_t frames_before_error = 0;
  const DatasetReader reader(path.string());
  try {
    reader.ForEachFrame([&](const SimFrame&) { ++frames_before_error; });
    FAIL() << "expected a throw";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()),
              "DatasetReader: '" + path.string() +
                  "': the frame at 20000000 ns lacks /imu, at stamp 30000000 ns (topic "
                  "/ground_truth/odom): expected all per-frame topics at one stamp before the "
                  "next stamp");
  }
  EXPECT_EQ(frames_before_error, 2u) << "the frames before the gap are passed on";
}

TEST_F(DatasetReaderTest, RejectsAHallArrayOf63Entries) {
  Recording r = ValidRecording();
  r.Edit<ros::HallReadings>("/whiskers/hall", 2, [](ros::HallReadings& h) { h.by_lsb.pop_back(); });
  EXPECT_EQ(SavedReadError(r),
            "by_lsb has 63 entries, at stamp 20000000 ns (topic "
            "/whiskers/hall): expected 64");
}

TEST_F(DatasetReaderTest, RejectsAStampThatGoesBack) {
  Recording r = ValidRecording();
  // Frame 3's messages before frame 2's: the file then runs 0, 1, 3, 2, 4.
  std::stable_partition(r.messages.begin(), r.messages.end(), [](const McapMessage& m) {
    return m.log_time_ns != 2 * kSyntheticFramePeriodNs;
  });
  std::stable_partition(r.messages.begin(), r.messages.end(), [](const McapMessage& m) {
    return m.log_time_ns <= 3 * kSyntheticFramePeriodNs;
  });
  const std::string error = ReadError(Save(r));
  EXPECT_CONTAINS(error,
                  "stamp is not after the previous frame's stamp 30000000 ns, at stamp "
                  "20000000 ns (topic /ground_truth/odom): expected strictly increasing");
}

TEST_F(DatasetReaderTest, RejectsTwoFramesAtTheSameStamp) {
  std::vector<SimFrame> frames = SyntheticFrames(3);
  frames[2].stamp_ns = frames[1].stamp_ns;  // DatasetWriter allows equal stamps
  const std::string error = ReadError(WriteDataset(frames));
  EXPECT_CONTAINS(error,
                  "stamp is not after the previous frame's stamp 10000000 ns, at stamp "
                  "10000000 ns (topic /ground_truth/odom)");
}

TEST_F(DatasetReaderTest, RejectsAHallReadingOutsideTheInt12Range) {
  std::vector<SimFrame> frames = SyntheticFrames(3);
  frames[1].hall_lsb[17][2] = 2048;
  EXPECT_CONTAINS(ReadError(WriteDataset(frames)),
                  "bz_lsb[17] is 2048, at stamp 10000000 ns (topic /whiskers/hall): expected a "
                  "12-bit reading in [-2048, 2047]");
  frames[1].hall_lsb[17][2] = -2048;  // the range's ends are valid
  frames[2].hall_lsb[0][0] = 2047;
  EXPECT_EQ(ReadError(WriteDataset(frames, MakeSyntheticDatasetInfo(), "ends.mcap")), "");
}

TEST_F(DatasetReaderTest, RejectsANonFiniteValue) {
  std::vector<SimFrame> frames = SyntheticFrames(2);
  frames[1].gyro_radps.y() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_CONTAINS(ReadError(WriteDataset(frames)),
                  "angular_velocity.y is nan, at stamp 10000000 ns (topic /imu): expected a "
                  "finite number");
}

TEST_F(DatasetReaderTest, RejectsAnMcapWithoutWhiskerbenchMetadata) {
  Recording r = ValidRecording();
  r.metadata.clear();
  EXPECT_EQ(SavedReadError(r),
            "no 'whiskerbench' metadata record: expected a whiskerbench "
            "dataset written by DatasetWriter (docs/dataset.md)");
}

TEST_F(DatasetReaderTest, RejectsAnUnknownFormatVersion) {
  Recording r = ValidRecording();
  r.WhiskerbenchMetadata()["format_version"] = "2";
  EXPECT_EQ(SavedReadError(r),
            "metadata 'whiskerbench' key 'format_version' is '2': "
            "expected 1 (the only format version this reader knows)");
}

TEST_F(DatasetReaderTest, RejectsAMissingMetadataKey) {
  Recording r = ValidRecording();
  r.WhiskerbenchMetadata().erase("sensor_rate_hz");
  EXPECT_CONTAINS(ReadError(Save(r)), "key 'sensor_rate_hz' is missing");
}

TEST_F(DatasetReaderTest, RejectsAMalformedWhiskerLayout) {
  Recording r = ValidRecording();
  std::string& layout = r.WhiskerbenchMetadata()["whisker_layout"];
  const std::string valid = layout;
  layout.pop_back();  // cut the closing brace
  EXPECT_CONTAINS(ReadError(Save(r)), "key 'whisker_layout' is not valid JSON");

  nlohmann::json json = nlohmann::json::parse(valid);
  json["whiskers"][5]["rotation_xyzw"] = {0, 0, 0, 2};
  layout = json.dump();
  EXPECT_CONTAINS(ReadError(Save(r)),
                  "key 'whisker_layout' whiskers[5].rotation_xyzw is not a unit quaternion");
}

TEST_F(DatasetReaderTest, ReportsATruncatedFileWithItsName) {
  const fs::path path = WriteDataset(SyntheticFrames(5));
  fs::resize_file(path, fs::file_size(path) / 2);
  const std::string error = ReadError(path);
  EXPECT_CONTAINS(error, "McapReader: '" + path.string() + "'");
}

}  // namespace
}  // namespace wb
