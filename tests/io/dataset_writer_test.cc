// DatasetWriter: atomic creation, cleanup on abort, determinism, and the
// topics, types and values of docs/dataset.md, read back with McapReader.

#include "io/dataset_writer.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "io/mcap_reader.h"
#include "io/ros_messages.h"
#include "tests/io/synthetic_dataset.h"
#include "tests/common/per_test_directory.h"

namespace wb {
namespace {

namespace fs = std::filesystem;
using testing::MakeSyntheticDatasetInfo;
using testing::MakeSyntheticFrame;

std::string ReadFileBytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

class DatasetWriterTest : public PerTestDirectoryTest {
 protected:

  // Writes 'frames' synthetic frames to 'path' and closes.
  static void WriteDataset(const fs::path& path, int frames,
                           const std::string& compression = McapWriterOptions().compression) {
    DatasetWriter writer(path.string(), MakeSyntheticDatasetInfo(), compression);
    for (int k = 0; k < frames; ++k) writer.Write(MakeSyntheticFrame(k));
    writer.Close();
  }

  size_t FilesInDir() const {
    return static_cast<size_t>(
        std::distance(fs::directory_iterator(dir_), fs::directory_iterator()));
  }

};

TEST_F(DatasetWriterTest, FileAppearsOnlyAfterClose) {
  const fs::path path = dir_ / "run.mcap";
  DatasetWriter writer(path.string(), MakeSyntheticDatasetInfo());
  for (int k = 0; k < 5; ++k) writer.Write(MakeSyntheticFrame(k));
  EXPECT_FALSE(fs::exists(path));
  EXPECT_TRUE(fs::exists(writer.temp_path()));
  EXPECT_EQ(fs::path(writer.temp_path()).parent_path(), dir_)
      << "temp file must be next to the final path";
  writer.Close();
  EXPECT_TRUE(fs::exists(path));
  EXPECT_FALSE(fs::exists(writer.temp_path()));
  EXPECT_EQ(FilesInDir(), 1u);
  EXPECT_THROW(writer.Write(MakeSyntheticFrame(5)), std::runtime_error);
}

TEST_F(DatasetWriterTest, DestructionWithoutCloseLeavesNothingAndKeepsAnOldFile) {
  const fs::path path = dir_ / "run.mcap";
  {
    DatasetWriter writer(path.string(), MakeSyntheticDatasetInfo());
    writer.Write(MakeSyntheticFrame(0));
  }
  EXPECT_EQ(FilesInDir(), 0u);

  std::ofstream(path) << "previous dataset";
  {
    DatasetWriter writer(path.string(), MakeSyntheticDatasetInfo());
    writer.Write(MakeSyntheticFrame(0));
  }
  EXPECT_EQ(ReadFileBytes(path), "previous dataset");
  EXPECT_EQ(FilesInDir(), 1u);
}

TEST_F(DatasetWriterTest, UnwritablePathThrowsAtConstruction) {
  const fs::path path = dir_ / "no_such_dir" / "run.mcap";
  try {
    DatasetWriter writer(path.string(), MakeSyntheticDatasetInfo());
    FAIL() << "expected a throw";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("cannot create '" + path.string()), std::string::npos) << what;
    EXPECT_NE(what.find("No such file or directory"), std::string::npos) << what;
  }
}

TEST_F(DatasetWriterTest, InvalidInfoAndStampsThrowWithoutLeavingFiles) {
  DatasetInfo info = MakeSyntheticDatasetInfo();
  info.metadata["seed"] = "7";  // reserved
  EXPECT_THROW(DatasetWriter((dir_ / "a.mcap").string(), info), std::runtime_error);
  info = MakeSyntheticDatasetInfo();
  info.library.clear();
  EXPECT_THROW(DatasetWriter((dir_ / "b.mcap").string(), info), std::runtime_error);
  EXPECT_EQ(FilesInDir(), 0u);

  DatasetWriter writer((dir_ / "c.mcap").string(), MakeSyntheticDatasetInfo());
  writer.Write(MakeSyntheticFrame(3));
  EXPECT_THROW(writer.Write(MakeSyntheticFrame(2)), std::runtime_error);  // time going back
}

TEST_F(DatasetWriterTest, SameFramesGiveByteIdenticalFiles) {
  fs::create_directories(dir_ / "one");
  fs::create_directories(dir_ / "two");
  WriteDataset(dir_ / "one" / "run.mcap", 250);  // more than one chunk
  WriteDataset(dir_ / "two" / "run.mcap", 250);
  const std::string one = ReadFileBytes(dir_ / "one" / "run.mcap");
  ASSERT_GT(McapReader((dir_ / "one" / "run.mcap").string()).chunk_count(), 1u);
  EXPECT_TRUE(one == ReadFileBytes(dir_ / "two" / "run.mcap"));
}

TEST_F(DatasetWriterTest, CompressionChangesTheBytesNotTheMessages) {
  std::map<std::string, std::vector<McapMessage>> messages;  // compression -> messages
  std::map<std::string, uint64_t> size_bytes;
  for (const std::string compression : {"", "zstd", "lz4"}) {
    const fs::path path = dir_ / ("run_" + compression + ".mcap");
    WriteDataset(path, 250, compression);
    const McapReader reader(path.string());
    for (const McapChunkIndex& index : reader.chunk_indexes()) EXPECT_EQ(index.compression, compression);
    reader.ForEachMessage([&](const McapMessage& m) { messages[compression].push_back(m); });
    size_bytes[compression] = fs::file_size(path);
  }
  ASSERT_EQ(messages[""].size(), messages["zstd"].size());
  ASSERT_EQ(messages[""].size(), messages["lz4"].size());
  for (size_t i = 0; i < messages[""].size(); ++i) {
    EXPECT_TRUE(messages[""][i].data == messages["zstd"][i].data) << i;
    EXPECT_TRUE(messages[""][i].data == messages["lz4"][i].data) << i;
  }
  EXPECT_LT(size_bytes["zstd"], size_bytes[""] / 2);
  EXPECT_LT(size_bytes["lz4"], size_bytes[""]);
  // The writer's default is zstd.
  WriteDataset(dir_ / "default.mcap", 250);
  EXPECT_TRUE(ReadFileBytes(dir_ / "default.mcap") == ReadFileBytes(dir_ / "run_zstd.mcap"));
}

TEST_F(DatasetWriterTest, HasTheDocumentedTopicsTypesAndCounts) {
  constexpr int kFrames = 250;
  const fs::path path = dir_ / "run.mcap";
  WriteDataset(path, kFrames);
  const McapReader reader(path.string());

  EXPECT_EQ(reader.header().profile, "ros2");
  EXPECT_EQ(reader.header().library, "whiskerbench-test 0.0.0");
  EXPECT_GT(reader.chunk_count(), 1u);
  const std::map<std::string, std::string> expected_types = {
      {"/ground_truth/odom", "nav_msgs/msg/Odometry"},
      {"/odom", "nav_msgs/msg/Odometry"},
      {"/imu", "sensor_msgs/msg/Imu"},
      {"/screws/joint_states", "sensor_msgs/msg/JointState"},
      {"/screws/command", "sensor_msgs/msg/JointState"},
      {"/tf", "tf2_msgs/msg/TFMessage"},
      {"/tf_static", "tf2_msgs/msg/TFMessage"},
      {"/whiskers/hall", "whiskerbench_msgs/msg/HallReadings"},
      {"/whiskers/truth", "whiskerbench_msgs/msg/WhiskerTruth"},
      {"/whiskers", "robominer_msgs/msg/WhiskerArray"},
  };
  ASSERT_EQ(reader.channels().size(), expected_types.size());
  EXPECT_EQ(reader.schemas().size(), 7u) << "one schema per type";
  const McapStatistics& stats = reader.statistics().value();
  for (const auto& [topic, type] : expected_types) {
    const McapChannel& channel = reader.ChannelByTopic(topic);
    const McapSchema& schema = reader.schemas().at(channel.schema_id);
    EXPECT_EQ(schema.name, type) << topic;
    EXPECT_EQ(schema.encoding, "ros2msg") << topic;
    EXPECT_EQ(schema.data, ros::Ros2MsgSchema(type)) << topic;
    EXPECT_EQ(channel.message_encoding, "cdr") << topic;
    // /whiskers: the frames on 50 ms steps, every 5th of 100 Hz.
    const uint64_t expected_count = topic == "/tf_static" ? 1u : topic == "/whiskers" ? kFrames / 5 : kFrames;
    EXPECT_EQ(stats.channel_message_counts.at(channel.id), expected_count) << topic;
  }
  EXPECT_NE(
      reader.ChannelByTopic("/tf_static").metadata.at("offered_qos_profiles").find("durability: 1"),
      std::string::npos);
  EXPECT_EQ(reader.ChannelByTopic("/odom").metadata.at("offered_qos_profiles"), "");
  EXPECT_EQ(stats.message_end_time_ns, uint64_t{kFrames - 1} * testing::kSyntheticFramePeriodNs);
}

TEST_F(DatasetWriterTest, MessagesCarryTheFrameValues) {
  const fs::path path = dir_ / "run.mcap";
  WriteDataset(path, 3);
  const McapReader reader(path.string());
  const SimFrame frame = MakeSyntheticFrame(2);
  const DatasetInfo info = MakeSyntheticDatasetInfo();

  const McapMessage odom_msg = reader.ReadMessages("/odom").at(2);
  EXPECT_EQ(odom_msg.log_time_ns, uint64_t(frame.stamp_ns));
  EXPECT_EQ(odom_msg.publish_time_ns, uint64_t(frame.stamp_ns));
  const auto odom = ros::DeserializeMessage<ros::Odometry>(odom_msg.data);
  EXPECT_EQ(odom.header.frame_id, "odom");
  EXPECT_EQ(odom.child_frame_id, "base_link");
  EXPECT_EQ(odom.header.stamp.nanosec, 20'000'000u);
  EXPECT_DOUBLE_EQ(odom.pose.pose.position.x, frame.T_odom_robot.translation().x());
  EXPECT_NEAR(odom.pose.pose.orientation.z, std::sin(0.049 * 0.02 / 2), 1e-12);
  EXPECT_EQ(odom.twist.twist.linear.x, 0.099);
  EXPECT_EQ(odom.twist.covariance[0], 0.025);
  EXPECT_EQ(odom.twist.covariance[7], 0.005);
  EXPECT_EQ(odom.twist.covariance[35], 0.05);

  const auto truth =
      ros::DeserializeMessage<ros::Odometry>(reader.ReadMessages("/ground_truth/odom").at(2).data);
  EXPECT_EQ(truth.header.frame_id, "world");
  EXPECT_EQ(truth.child_frame_id, "base_link_gt");
  EXPECT_DOUBLE_EQ(truth.pose.pose.position.x, frame.T_world_robot.translation().x());

  const auto imu = ros::DeserializeMessage<ros::Imu>(reader.ReadMessages("/imu").at(2).data);
  EXPECT_EQ(imu.header.frame_id, "base_link");
  EXPECT_EQ(imu.orientation_covariance[0], -1.0);
  EXPECT_EQ(imu.angular_velocity.z, frame.gyro_radps.z());
  EXPECT_EQ(imu.angular_velocity_covariance[4], 0.0027);
  EXPECT_EQ(imu.linear_acceleration.z, 9.81);
  EXPECT_EQ(imu.linear_acceleration_covariance[8], 0.09);

  const auto joints = ros::DeserializeMessage<ros::JointState>(
      reader.ReadMessages("/screws/joint_states").at(2).data);
  EXPECT_EQ(joints.name, (std::vector<std::string>{"FR", "RR", "RL", "FL"}));
  EXPECT_EQ(joints.position[3], frame.screw_angle_rad[3]);
  EXPECT_EQ(joints.velocity[1], frame.screw_meas_radps[1]);
  const auto command =
      ros::DeserializeMessage<ros::JointState>(reader.ReadMessages("/screws/command").at(2).data);
  EXPECT_EQ(command.velocity[2], frame.screw_cmd_radps[2]);
  EXPECT_TRUE(command.position.empty());

  const auto tf = ros::DeserializeMessage<ros::TFMessage>(reader.ReadMessages("/tf").at(2).data);
  ASSERT_EQ(tf.transforms.size(), 2u);
  EXPECT_EQ(tf.transforms[0].header.frame_id, "odom");
  EXPECT_EQ(tf.transforms[0].child_frame_id, "base_link");
  EXPECT_EQ(tf.transforms[1].header.frame_id, "world");
  EXPECT_EQ(tf.transforms[1].child_frame_id, "base_link_gt");

  const std::vector<McapMessage> statics = reader.ReadMessages("/tf_static");
  ASSERT_EQ(statics.size(), 1u);
  EXPECT_EQ(statics[0].log_time_ns, 0u);
  const auto tf_static = ros::DeserializeMessage<ros::TFMessage>(statics[0].data);
  ASSERT_EQ(tf_static.transforms.size(), size_t{kNumWhiskers});
  EXPECT_EQ(tf_static.transforms[0].child_frame_id, "whisker_00");
  EXPECT_EQ(tf_static.transforms[63].child_frame_id, "whisker_63");
  EXPECT_EQ(tf_static.transforms[63].header.frame_id, "base_link");
  EXPECT_DOUBLE_EQ(tf_static.transforms[13].transform.translation.y,
                   info.mounts[13].T_robot_whisker.translation().y());

  const auto hall =
      ros::DeserializeMessage<ros::HallReadings>(reader.ReadMessages("/whiskers/hall").at(2).data);
  EXPECT_EQ(hall.lsb_mt, 0.098f);
  ASSERT_EQ(hall.bx_lsb.size(), size_t{kNumWhiskers});
  EXPECT_EQ(hall.bx_lsb[5], frame.hall_lsb[5][0]);
  EXPECT_EQ(hall.by_lsb[5], frame.hall_lsb[5][1]);
  EXPECT_EQ(hall.bz_lsb[63], frame.hall_lsb[63][2]);

  const auto whiskers =
      ros::DeserializeMessage<ros::WhiskerTruth>(reader.ReadMessages("/whiskers/truth").at(2).data);
  ASSERT_EQ(whiskers.tip_robot.size(), size_t{kNumWhiskers});
  EXPECT_EQ(whiskers.tip_robot[10].x, frame.tip_robot_m[10].x());
  EXPECT_EQ(whiskers.deflection_y_rad[10], static_cast<float>(frame.deflection_rad[10].y()));
  EXPECT_EQ(whiskers.in_contact[5], frame.in_contact[5]);
  EXPECT_EQ(whiskers.in_contact[6], frame.in_contact[6]);
}

TEST_F(DatasetWriterTest, Rm3WhiskersGoOutEvery50MsWithTheReadingsOfThatFrame) {
  const fs::path path = dir_ / "run.mcap";
  WriteDataset(path, 11);
  const std::vector<McapMessage> messages = McapReader(path.string()).ReadMessages("/whiskers");
  ASSERT_EQ(messages.size(), 3u);  // 0, 50 and 100 ms
  EXPECT_EQ(messages[1].log_time_ns, 50'000'000u);
  EXPECT_EQ(messages[2].log_time_ns, 100'000'000u);
  const auto whiskers = ros::DeserializeMessage<ros::WhiskerArray>(messages[1].data);
  EXPECT_EQ(whiskers.header.stamp.nanosec, 50'000'000u);
  EXPECT_EQ(whiskers.representation, "Spherical");
  ASSERT_EQ(whiskers.whiskers.size(), size_t{kNumWhiskers});
  const std::array<float, 3> expected =
      Rm3WhiskerValues(MakeSyntheticFrame(5).hall_lsb[13], Rm3Representation::kSpherical);
  EXPECT_EQ(whiskers.whiskers[13].x, expected[0]);
  EXPECT_EQ(whiskers.whiskers[13].y, expected[1]);
  EXPECT_EQ(whiskers.whiskers[13].z, expected[2]);
}

TEST_F(DatasetWriterTest, Rm3WhiskersAreCartesianWhenTheInfoSaysSo) {
  DatasetInfo info = MakeSyntheticDatasetInfo();
  info.rm3_representation = Rm3Representation::kCartesian;
  DatasetWriter writer((dir_ / "run.mcap").string(), info);
  writer.Write(MakeSyntheticFrame(0));
  writer.Close();
  const auto whiskers = ros::DeserializeMessage<ros::WhiskerArray>(
      McapReader((dir_ / "run.mcap").string()).ReadMessages("/whiskers").at(0).data);
  EXPECT_EQ(whiskers.representation, "Cartesian");
  EXPECT_FLOAT_EQ(whiskers.whiskers[0].z, static_cast<float>(1000 * 0.098));  // bz_lsb 1000 + i
}

TEST_F(DatasetWriterTest, ASensorRateOffTheRm3Drivers50MsStepsIsRefusedBeforeAnyFileExists) {
  DatasetInfo info = MakeSyntheticDatasetInfo();
  info.sensor_rate_hz = 50;
  try {
    DatasetWriter((dir_ / "run.mcap").string(), info);
    FAIL() << "expected a throw";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "DatasetWriter: sensor_rate_hz must be a multiple of 20 Hz, so that frames fall on the "
                           "RM3 driver's 50 ms /whiskers steps (e.g. 20, 100 or 200 Hz), got 50");
  }
  EXPECT_EQ(FilesInDir(), 0u);
}

TEST_F(DatasetWriterTest, MetadataRecordsProvenanceAndLayout) {
  const fs::path path = dir_ / "run.mcap";
  WriteDataset(path, 1);
  const McapReader reader(path.string());
  ASSERT_EQ(reader.metadata().size(), 1u);
  EXPECT_EQ(reader.metadata()[0].name, "whiskerbench");
  const auto& m = reader.metadata()[0].entries;
  EXPECT_EQ(m.at("format_version"), "1");
  EXPECT_EQ(m.at("seed"), "42");
  EXPECT_EQ(m.at("track"), "synthetic_oval");
  EXPECT_EQ(m.at("loops"), "2");
  EXPECT_EQ(m.at("sensor_rate_hz"), "100.0");
  EXPECT_EQ(m.at("library"), "whiskerbench-test 0.0.0");
  EXPECT_EQ(m.at("physics.time_step_s"), "0.001");
  EXPECT_EQ(m.at("git_revision"), "test");

  const nlohmann::json layout = nlohmann::json::parse(m.at("whisker_layout"));
  EXPECT_EQ(layout.at("parent_frame_id"), "base_link");
  ASSERT_EQ(layout.at("whiskers").size(), size_t{kNumWhiskers});
  const nlohmann::json& w = layout.at("whiskers").at(13);
  const DatasetInfo info = MakeSyntheticDatasetInfo();
  EXPECT_EQ(w.at("frame_id"), "whisker_13");
  EXPECT_EQ(w.at("array"), 1);
  EXPECT_EQ(w.at("column"), 5);
  EXPECT_EQ(w.at("mast_length_m").get<double>(), 0.15);
  EXPECT_EQ(w.at("translation_m").at(0).get<double>(),
            info.mounts[13].T_robot_whisker.translation().x());
  const Eigen::Quaterniond q(info.mounts[13].T_robot_whisker.linear());
  EXPECT_NEAR(std::abs(w.at("rotation_xyzw").at(0).get<double>()), std::abs(q.x()), 1e-15);
}

}  // namespace
}  // namespace wb
