// The contact export's format: a frame's contacts as sensor_msgs/msg/PointCloud2
// (layout, bytes, CDR round trip, Humble's schema text) and the export file's
// topics, whose /odom and /tf are the dataset's own messages.

#include "io/contacts_writer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include "io/dataset_writer.h"
#include "io/mcap_reader.h"
#include "tests/common/per_test_directory.h"
#include "tests/io/synthetic_dataset.h"

namespace wb {
namespace {

using testing::MakeSyntheticDatasetInfo;
using testing::MakeSyntheticFrame;

// The float32 at `offset` of `data`, read as the little-endian bytes a reader on any machine sees.
float Float32At(const std::vector<uint8_t>& data, size_t offset) {
  uint32_t bits = 0;
  for (size_t i = 0; i < 4; ++i) bits |= static_cast<uint32_t>(data[offset + i]) << (8 * i);
  float value = 0;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}

TEST(ContactCloud, HoldsXyzAsFloat32AndTheWhiskerAsUint16InLittleEndianPointsOf16Bytes) {
  const ros::Header header{ros::TimeFromNanoseconds(1'500'000'000), "base_link"};
  const ros::PointCloud2 cloud = ContactCloud(header, {{5, {1.0, -0.25, 0.125}}, {63, {0.1, 0.2, 0.3}}});
  EXPECT_EQ(cloud.header.frame_id, "base_link");
  EXPECT_EQ(cloud.header.stamp.sec, 1);
  EXPECT_EQ(cloud.header.stamp.nanosec, 500'000'000u);
  EXPECT_EQ(cloud.height, 1u);
  EXPECT_EQ(cloud.width, 2u);
  ASSERT_EQ(cloud.fields.size(), 4u);
  const char* names[] = {"x", "y", "z", "whisker"};
  for (size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(cloud.fields[i].name, names[i]);
    EXPECT_EQ(cloud.fields[i].offset, 4 * i);
    EXPECT_EQ(cloud.fields[i].datatype, i < 3 ? 7 : 4) << "FLOAT32 = 7, UINT16 = 4";
    EXPECT_EQ(cloud.fields[i].count, 1u);
  }
  EXPECT_FALSE(cloud.is_bigendian);
  EXPECT_EQ(cloud.point_step, 16u);
  EXPECT_EQ(cloud.row_step, 32u);
  EXPECT_TRUE(cloud.is_dense);
  ASSERT_EQ(cloud.data.size(), 32u);
  // 1.0f = 0x3f800000, -0.25f = 0xbe800000, 0.125f = 0x3e000000; whisker 5; two zero bytes.
  const std::vector<uint8_t> first(cloud.data.begin(), cloud.data.begin() + 16);
  EXPECT_EQ(first, (std::vector<uint8_t>{0x00, 0x00, 0x80, 0x3f, 0x00, 0x00, 0x80, 0xbe, 0x00, 0x00, 0x00, 0x3e,
                                          0x05, 0x00, 0x00, 0x00}));
  EXPECT_EQ(Float32At(cloud.data, 16), 0.1f);
  EXPECT_EQ(Float32At(cloud.data, 20), 0.2f);
  EXPECT_EQ(Float32At(cloud.data, 24), 0.3f);
  EXPECT_EQ(cloud.data[28], 63);
}

TEST(ContactCloud, AFrameWithoutContactIsAnEmptyCloudWithItsFields) {
  const ros::PointCloud2 cloud = ContactCloud({ros::TimeFromNanoseconds(0), "base_link"}, {});
  EXPECT_EQ(cloud.height, 1u);
  EXPECT_EQ(cloud.width, 0u);
  EXPECT_EQ(cloud.row_step, 0u);
  EXPECT_TRUE(cloud.data.empty());
  EXPECT_EQ(cloud.fields.size(), 4u);
  EXPECT_EQ(cloud.point_step, 16u);
  EXPECT_TRUE(cloud.is_dense);
}

TEST(ContactCloud, IsNotDenseWithANonFiniteTip) {
  EXPECT_FALSE(ContactCloud({}, {{1, {0.0, std::nan(""), 0.0}}}).is_dense);
}

TEST(ContactCloud, SurvivesACdrRoundTrip) {
  const ros::PointCloud2 cloud = ContactCloud({ros::TimeFromNanoseconds(42), "base_link"}, {{7, {0.5, 0.25, -1.0}}});
  const std::vector<uint8_t> bytes = ros::SerializeMessage(cloud);
  const ros::PointCloud2 back = ros::DeserializeMessage<ros::PointCloud2>(bytes);
  EXPECT_EQ(back.header.frame_id, "base_link");
  EXPECT_EQ(back.header.stamp.nanosec, 42u);
  EXPECT_EQ(back.width, 1u);
  ASSERT_EQ(back.fields.size(), 4u);
  EXPECT_EQ(back.fields[3].name, "whisker");
  EXPECT_EQ(back.fields[3].offset, 12u);
  EXPECT_EQ(back.fields[3].datatype, ros::PointField::kUint16);
  EXPECT_EQ(back.point_step, 16u);
  EXPECT_EQ(back.data, cloud.data);
  EXPECT_TRUE(back.is_dense);
  // The blob goes as uint8[]: its count, then its bytes, then is_dense, last.
  EXPECT_EQ(bytes.back(), 1) << "is_dense";
}

TEST(ContactCloud, SchemaIsHumblesPointCloud2WithItsDependenciesAppended) {
  const std::string separator = std::string(80, '=') + "\n";
  EXPECT_EQ(ros::Ros2MsgSchema("sensor_msgs/msg/PointCloud2"),
            "std_msgs/Header header\n"
            "uint32 height\n"
            "uint32 width\n"
            "sensor_msgs/PointField[] fields\n"
            "bool is_bigendian\n"
            "uint32 point_step\n"
            "uint32 row_step\n"
            "uint8[] data\n"
            "bool is_dense\n" +
                separator +
                "MSG: std_msgs/Header\n"
                "builtin_interfaces/Time stamp\n"
                "string frame_id\n" +
                separator +
                "MSG: builtin_interfaces/Time\n"
                "int32 sec\n"
                "uint32 nanosec\n" +
                separator +
                "MSG: sensor_msgs/PointField\n"
                "uint8 INT8 = 1\n"
                "uint8 UINT8 = 2\n"
                "uint8 INT16 = 3\n"
                "uint8 UINT16 = 4\n"
                "uint8 INT32 = 5\n"
                "uint8 UINT32 = 6\n"
                "uint8 FLOAT32 = 7\n"
                "uint8 FLOAT64 = 8\n"
                "string name\n"
                "uint32 offset\n"
                "uint8 datatype\n"
                "uint32 count\n");
}

class ContactsWriterTest : public PerTestDirectoryTest {
 protected:
  // `frames` synthetic frames, whisker k of frame k in contact, with mounts of whiskers 3 and 40.
  std::string WriteExport(int frames) {
    const std::string path = (dir_ / "contacts.mcap").string();
    std::ofstream out(path, std::ios::binary);
    McapWriterOptions mcap;
    mcap.library = "contacts_writer_test";
    const DatasetInfo info = MakeSyntheticDatasetInfo();
    ContactsWriter writer(out, mcap, {{40, info.mounts[40].T_robot_whisker}, {3, info.mounts[3].T_robot_whisker}},
                          {{"configuration", "custom:3,40"}});
    for (int k = 0; k < frames; ++k) {
      std::vector<WhiskerContact> contacts;
      if (k % 2 == 1) contacts.push_back({k, {0.01 * k, 0.0, -0.1}});
      writer.Write(MakeSyntheticFrame(k), contacts);
    }
    writer.Finish();
    return path;
  }
};

TEST_F(ContactsWriterTest, WritesOneCloudOdometryAndTransformPerFrameAndTheEnabledMountsOnce) {
  const McapReader mcap(WriteExport(6));
  EXPECT_EQ(mcap.header().profile, "ros2");
  ASSERT_EQ(mcap.channels().size(), 4u);
  EXPECT_EQ(mcap.schemas().at(mcap.ChannelByTopic("/whiskers/contacts").schema_id).name, "sensor_msgs/msg/PointCloud2");
  const std::vector<McapMessage> clouds = mcap.ReadMessages("/whiskers/contacts");
  ASSERT_EQ(clouds.size(), 6u);
  for (size_t k = 0; k < clouds.size(); ++k) {
    const auto cloud = ros::DeserializeMessage<ros::PointCloud2>(clouds[k].data);
    EXPECT_EQ(clouds[k].log_time_ns, MakeSyntheticFrame(static_cast<int>(k)).stamp_ns);
    EXPECT_EQ(cloud.width, k % 2) << "every frame gets a cloud, also one without contact";
  }
  EXPECT_EQ(mcap.ReadMessages("/odom").size(), 6u);
  EXPECT_EQ(mcap.ReadMessages("/tf").size(), 6u);
  const std::vector<McapMessage> statics = mcap.ReadMessages("/tf_static");
  ASSERT_EQ(statics.size(), 1u);
  const auto tf_static = ros::DeserializeMessage<ros::TFMessage>(statics[0].data);
  ASSERT_EQ(tf_static.transforms.size(), 2u);
  EXPECT_EQ(tf_static.transforms[0].header.frame_id, "base_link");
  EXPECT_EQ(tf_static.transforms[0].child_frame_id, "whisker_03");
  EXPECT_EQ(tf_static.transforms[1].child_frame_id, "whisker_40");
  EXPECT_NE(mcap.ChannelByTopic("/tf_static").metadata.at("offered_qos_profiles").find("durability: 1"),
            std::string::npos);
  ASSERT_EQ(mcap.metadata().size(), 1u);
  EXPECT_EQ(mcap.metadata()[0].name, "whiskerbench_export");
  EXPECT_EQ(mcap.metadata()[0].entries.at("configuration"), "custom:3,40");
}

TEST_F(ContactsWriterTest, OdometryIsTheDatasetsOwnMessageAndTfItsOdomTransform) {
  const McapReader exported(WriteExport(4));
  const std::string dataset_path = (dir_ / "dataset.mcap").string();
  DatasetWriter dataset(dataset_path, MakeSyntheticDatasetInfo());
  for (int k = 0; k < 4; ++k) dataset.Write(MakeSyntheticFrame(k));
  dataset.Close();
  const McapReader recorded(dataset_path);
  const std::vector<McapMessage> odom = exported.ReadMessages("/odom");
  const std::vector<McapMessage> recorded_odom = recorded.ReadMessages("/odom");
  const std::vector<McapMessage> tf = exported.ReadMessages("/tf");
  const std::vector<McapMessage> recorded_tf = recorded.ReadMessages("/tf");
  ASSERT_EQ(odom.size(), 4u);
  ASSERT_EQ(recorded_odom.size(), 4u);
  for (size_t k = 0; k < odom.size(); ++k) {
    EXPECT_EQ(odom[k].data, recorded_odom[k].data) << k;
    const auto transforms = ros::DeserializeMessage<ros::TFMessage>(tf[k].data).transforms;
    const auto recorded_transforms = ros::DeserializeMessage<ros::TFMessage>(recorded_tf[k].data).transforms;
    ASSERT_EQ(transforms.size(), 1u) << "odom -> base_link only: the estimators never see the truth";
    EXPECT_EQ(ros::SerializeMessage(transforms[0]), ros::SerializeMessage(recorded_transforms[0]));
    EXPECT_EQ(transforms[0].child_frame_id, "base_link");
  }
}

TEST_F(ContactsWriterTest, RefusesAStampThatDoesNotIncrease) {
  std::ostringstream out;
  McapWriterOptions mcap;
  mcap.library = "contacts_writer_test";
  ContactsWriter writer(out, mcap, {}, {});
  writer.Write(MakeSyntheticFrame(2), {});
  try {
    writer.Write(MakeSyntheticFrame(2), {});
    FAIL() << "took the same stamp twice";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(),
                 "ContactsWriter::Write: frame stamp 20000000 ns; expected >= 0 and above the previous stamp "
                 "20000000 ns");
  }
}

}  // namespace
}  // namespace wb
