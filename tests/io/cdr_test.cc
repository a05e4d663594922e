// Byte-exact CDR checks against the sizes and layouts verified with @foxglove/rosmsg2-serialization
// ([npm-readers]; the verification is ours).

#include "io/cdr.h"

#include <gtest/gtest.h>

#include <cstring>

#include "io/ros_messages.h"

namespace wb {
namespace {

using ros::Header;

// Little-endian float64 at a file offset (payload offset + 4).
double F64At(const std::vector<uint8_t>& bytes, size_t file_offset) {
  double v;
  std::memcpy(&v, bytes.data() + file_offset, sizeof v);  // the test host is little-endian
  return v;
}
uint32_t U32At(const std::vector<uint8_t>& bytes, size_t file_offset) {
  uint32_t v;
  std::memcpy(&v, bytes.data() + file_offset, sizeof v);
  return v;
}

ros::PoseStamped MakePoseStamped(const std::string& frame_id) {
  ros::PoseStamped msg;
  msg.header = Header{{1, 2}, frame_id};
  msg.pose.position = {1.0, 2.0, 3.0};
  msg.pose.orientation = {0.0, 0.0, 0.0, 1.0};
  return msg;
}

TEST(CdrWriterTest, StartsWithLittleEndianEncapsulationHeader) {
  EXPECT_EQ(CdrWriter().bytes(), (std::vector<uint8_t>{0x00, 0x01, 0x00, 0x00}));
}

TEST(CdrWriterTest, AlignsPrimitivesFromThePayloadStartWithZeroPadding) {
  CdrWriter w;
  w.WriteU8(0xAA);
  w.WriteI16(-2);  // 1 pad byte
  w.WriteU8(0xBB);
  w.WriteF64(1.0);  // payload offset 5 -> 8: 3 pad bytes
  w.WriteBool(true);
  w.WriteU32(7);  // payload offset 17 -> 20
  const std::vector<uint8_t> expected = {
      0,    1, 0,    0,                          // header
      0xAA, 0, 0xFE, 0xFF, 0xBB, 0, 0,    0,     // u8, pad, i16, u8, pad
      0,    0, 0,    0,    0,    0, 0xF0, 0x3F,  // f64 1.0
      1,    0, 0,    0,                          // bool, pad
      7,    0, 0,    0};
  EXPECT_EQ(w.bytes(), expected);
}

TEST(CdrWriterTest, StringLengthCountsTheNul) {
  CdrWriter w;
  w.WriteString("");
  w.WriteString("ab");
  EXPECT_EQ(w.bytes(),
            (std::vector<uint8_t>{0, 1, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 3, 0, 0, 0, 'a', 'b', 0}));
}

TEST(CdrWriterTest, RejectsStringWithEmbeddedNul) {
  CdrWriter w;
  EXPECT_THROW(w.WriteString(std::string("a\0b", 3)), std::runtime_error);
}

TEST(CdrMessageSizeTest, PoseStampedMapIs76BytesWithTheVerifiedPrefix) {
  const std::vector<uint8_t> bytes = ros::SerializeMessage(MakePoseStamped("map"));
  ASSERT_EQ(bytes.size(), 76u);
  const std::vector<uint8_t> prefix = {0x00, 0x01, 0x00, 0x00, 0x01, 0x00, 0x00, 0x00, 0x02, 0x00,
                                       0x00, 0x00, 0x04, 0x00, 0x00, 0x00, 0x6d, 0x61, 0x70, 0x00,
                                       0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xf0, 0x3f};
  EXPECT_EQ(std::vector<uint8_t>(bytes.begin(), bytes.begin() + prefix.size()), prefix);
  EXPECT_EQ(F64At(bytes, 4 + 64), 1.0);  // orientation.w, last field
}

TEST(CdrMessageSizeTest, PoseStampedOdomIs84BytesWithSevenPadBytes) {
  const std::vector<uint8_t> bytes = ros::SerializeMessage(MakePoseStamped("odom"));
  ASSERT_EQ(bytes.size(), 84u);
  // strlen 5 ends at p17; p17..p23 are padding, position.x at p24.
  for (size_t p = 17; p < 24; ++p) EXPECT_EQ(bytes[4 + p], 0) << "payload offset " << p;
  EXPECT_EQ(F64At(bytes, 4 + 24), 1.0);
}

TEST(CdrMessageSizeTest, OdometryIs724BytesWithTheVerifiedOffsets) {
  ros::Odometry msg;
  msg.header = Header{{1, 2}, "odom"};
  msg.child_frame_id = "base_link";
  msg.pose.pose.position = {11, 12, 13};
  msg.pose.covariance[0] = 21;
  msg.twist.twist.linear = {31, 32, 33};
  msg.twist.covariance[0] = 41;
  msg.twist.covariance[35] = 42;
  const std::vector<uint8_t> bytes = ros::SerializeMessage(msg);
  ASSERT_EQ(bytes.size(), 724u);
  EXPECT_EQ(U32At(bytes, 4 + 8), 5u);      // "odom" length
  EXPECT_EQ(U32At(bytes, 4 + 20), 10u);    // "base_link" length
  EXPECT_EQ(F64At(bytes, 4 + 40), 11.0);   // pose.position.x
  EXPECT_EQ(F64At(bytes, 4 + 96), 21.0);   // pose.covariance[0]
  EXPECT_EQ(F64At(bytes, 4 + 384), 31.0);  // twist.linear.x
  EXPECT_EQ(F64At(bytes, 4 + 432), 41.0);  // twist.covariance[0]
  EXPECT_EQ(F64At(bytes, 4 + 712), 42.0);  // twist.covariance[35], ends at p720
}

TEST(CdrMessageSizeTest, ImuIs316Bytes) {
  ros::Imu msg;
  msg.header = Header{{1, 2}, "imu"};
  msg.orientation_covariance[0] = -1;
  msg.linear_acceleration_covariance[8] = 0.09;
  const std::vector<uint8_t> bytes = ros::SerializeMessage(msg);
  ASSERT_EQ(bytes.size(), 316u);
  EXPECT_EQ(F64At(bytes, 4 + 16 + 24), 1.0);  // orientation.w
  EXPECT_EQ(F64At(bytes, 4 + 48), -1.0);      // orientation_covariance[0]
  EXPECT_EQ(F64At(bytes, 4 + 304), 0.09);     // last field
}

TEST(CdrMessageSizeTest, TfMessageMapToBaseLinkIs100Bytes) {
  ros::TFMessage msg;
  ros::TransformStamped t;
  t.header = Header{{1, 2}, "map"};
  t.child_frame_id = "base_link";
  t.transform.translation = {1, 2, 3};
  msg.transforms.push_back(t);
  const std::vector<uint8_t> bytes = ros::SerializeMessage(msg);
  ASSERT_EQ(bytes.size(), 100u);
  EXPECT_EQ(U32At(bytes, 4 + 0), 1u);    // one transform
  EXPECT_EQ(F64At(bytes, 4 + 40), 1.0);  // translation.x after "base_link\0" + pad
  EXPECT_EQ(F64At(bytes, 4 + 88), 1.0);  // rotation.w, last field
}

TEST(CdrRoundTripTest, OurMessagesDecodeToWhatWasWritten) {
  ros::HallReadings hall;
  hall.header = Header{{3, 4}, "base_link"};
  hall.lsb_mt = 0.098f;
  hall.bx_lsb = {1, -2, 3};
  hall.by_lsb = {-4, 5};
  hall.bz_lsb = {2047, -2048};
  const auto hall_back = ros::DeserializeMessage<ros::HallReadings>(ros::SerializeMessage(hall));
  EXPECT_EQ(hall_back.header.frame_id, "base_link");
  EXPECT_EQ(hall_back.header.stamp.nanosec, 4u);
  EXPECT_EQ(hall_back.lsb_mt, 0.098f);
  EXPECT_EQ(hall_back.bx_lsb, hall.bx_lsb);
  EXPECT_EQ(hall_back.by_lsb, hall.by_lsb);
  EXPECT_EQ(hall_back.bz_lsb, hall.bz_lsb);

  ros::WhiskerTruth truth;
  truth.header = Header{{5, 6}, "base_link"};
  truth.tip_robot = {{1, 2, 3}, {4, 5, 6}};
  truth.deflection_x_rad = {0.5f, -0.5f};
  truth.deflection_y_rad = {0.25f, 0.0f};
  truth.in_contact = {true, false};
  const auto truth_back = ros::DeserializeMessage<ros::WhiskerTruth>(ros::SerializeMessage(truth));
  ASSERT_EQ(truth_back.tip_robot.size(), 2u);
  EXPECT_EQ(truth_back.tip_robot[1].z, 6.0);
  EXPECT_EQ(truth_back.deflection_x_rad, truth.deflection_x_rad);
  EXPECT_EQ(truth_back.deflection_y_rad, truth.deflection_y_rad);
  EXPECT_EQ(truth_back.in_contact, truth.in_contact);

  ros::JointState joints;
  joints.name = {"FR", "RR"};
  joints.velocity = {1.5, -2.5};
  const auto joints_back = ros::DeserializeMessage<ros::JointState>(ros::SerializeMessage(joints));
  EXPECT_EQ(joints_back.name, joints.name);
  EXPECT_TRUE(joints_back.position.empty());
  EXPECT_EQ(joints_back.velocity, joints.velocity);
}

TEST(CdrRoundTripTest, TheRm3WhiskerArrayDecodesToWhatWasWritten) {
  ros::WhiskerArray array;
  array.header = Header{{7, 8}, ""};
  array.num_mux = 8;
  array.num_sensors = 8;
  array.representation = "Spherical";
  array.whiskers.resize(2);
  array.whiskers[1].pos = {3, 4, -0.5f};
  array.whiskers[1].has_error = true;
  array.whiskers[1].x = 45.0f;
  array.whiskers[1].y = -12.5f;
  array.whiskers[1].z = 51.1f;
  const auto back = ros::DeserializeMessage<ros::WhiskerArray>(ros::SerializeMessage(array));
  EXPECT_EQ(back.header.stamp.sec, 7);
  EXPECT_EQ(back.num_mux, 8);
  EXPECT_EQ(back.num_sensors, 8);
  EXPECT_EQ(back.representation, "Spherical");
  ASSERT_EQ(back.whiskers.size(), 2u);
  EXPECT_FALSE(back.whiskers[0].has_error);
  EXPECT_EQ(back.whiskers[1].pos.row_num, 3);
  EXPECT_EQ(back.whiskers[1].pos.col_num, 4);
  EXPECT_EQ(back.whiskers[1].pos.offset_y, -0.5f);
  EXPECT_TRUE(back.whiskers[1].has_error);
  EXPECT_EQ(back.whiskers[1].x, 45.0f);
  EXPECT_EQ(back.whiskers[1].y, -12.5f);
  EXPECT_EQ(back.whiskers[1].z, 51.1f);
}

TEST(CdrMessageSizeTest, AWhiskerTakes24BytesWithPaddingBeforeOffsetYAndBeforeX) {
  ros::WhiskerArray array;
  array.whiskers.resize(1);
  array.whiskers[0].pos = {1, 2, -0.5f};
  array.whiskers[0].z = 2.0f;
  const std::vector<uint8_t> bytes = ros::SerializeMessage(array);
  // Payload: header (time 8, "" 5) to p13, two uint8 to p15, pad, "" p16..21, pad, count p24..28; the
  // whisker: two uint8 p28..30, pad, offset_y p32..36, bool p36, pad, x y z p40..52.
  ASSERT_EQ(bytes.size(), 4u + 52u);
  EXPECT_EQ(U32At(bytes, 4 + 24), 1u);
  EXPECT_EQ(bytes[4 + 28], 1);
  EXPECT_EQ(bytes[4 + 29], 2);
  float z;
  std::memcpy(&z, bytes.data() + 4 + 48, sizeof z);
  EXPECT_EQ(z, 2.0f);
}

TEST(CdrReaderTest, TruncatedMessageNamesTheOffset) {
  std::vector<uint8_t> bytes = ros::SerializeMessage(MakePoseStamped("map"));
  bytes.resize(26);  // cuts position.x (payload 16..24) short
  try {
    ros::DeserializeMessage<ros::PoseStamped>(bytes);
    FAIL() << "expected a throw";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("payload offset 16"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("float64"), std::string::npos) << e.what();
  }
}

TEST(CdrReaderTest, RejectsWrongEncapsulationAndOversizedCounts) {
  const std::vector<uint8_t> big_endian = {0x00, 0x00, 0x00, 0x00};
  EXPECT_THROW(CdrReader{big_endian}, std::runtime_error);
  const std::vector<uint8_t> too_short = {0x00, 0x01};
  EXPECT_THROW(CdrReader{too_short}, std::runtime_error);
  // A sequence count of 2^31 int16s in an 8-byte message must not allocate.
  const std::vector<uint8_t> huge_count = {0x00, 0x01, 0x00, 0x00, 0x00, 0x00, 0x00, 0x80};
  CdrReader reader(huge_count);
  std::vector<int16_t> values;
  EXPECT_THROW(reader.ReadSequence(values), std::runtime_error);
}

TEST(Ros2MsgSchemaTest, OdometrySchemaHasEveryDependencyOnce) {
  const std::string schema = ros::Ros2MsgSchema("nav_msgs/msg/Odometry");
  EXPECT_EQ(schema.rfind("# Pose in header.frame_id", 0), 0u) << "top-level text comes first";
  const std::string separator = std::string(80, '=') + "\nMSG: ";
  for (const char* dep :
       {"std_msgs/Header", "builtin_interfaces/Time", "geometry_msgs/PoseWithCovariance",
        "geometry_msgs/Pose", "geometry_msgs/Point", "geometry_msgs/Quaternion",
        "geometry_msgs/TwistWithCovariance", "geometry_msgs/Twist", "geometry_msgs/Vector3"}) {
    const std::string line = separator + dep + "\n";
    const size_t first = schema.find(line);
    EXPECT_NE(first, std::string::npos) << dep;
    EXPECT_EQ(schema.find(line, first + 1), std::string::npos) << dep << " appears twice";
  }
  EXPECT_NE(schema.find("float64 w 1\n"), std::string::npos);
}

TEST(Ros2MsgSchemaTest, TheRm3WhiskerArraySchemaIsTheRepositorysTextWithItsDependenciesAppended) {
  const std::string separator = std::string(80, '=') + "\n";
  EXPECT_EQ(ros::Ros2MsgSchema("robominer_msgs/msg/WhiskerArray"),
            "std_msgs/Header header\n"
            "uint8 num_mux\n"
            "uint8 num_sensors\n"
            "string representation\n"
            "Whisker[] whiskers\n" +
                separator +
                "MSG: std_msgs/Header\n"
                "builtin_interfaces/Time stamp\n"
                "string frame_id\n" +
                separator +
                "MSG: builtin_interfaces/Time\n"
                "int32 sec\n"
                "uint32 nanosec\n" +
                separator +
                "MSG: robominer_msgs/Whisker\n"
                "WhiskerPosInGrid pos\n"
                "bool has_error\n"
                "float32 x\n"
                "float32 y\n"
                "float32 z\n" +
                separator +
                "MSG: robominer_msgs/WhiskerPosInGrid\n"
                "uint8 row_num\n"
                "uint8 col_num\n"
                "float32 offset_y\n");
}

TEST(Ros2MsgSchemaTest, UnknownTypeThrows) {
  EXPECT_THROW(ros::Ros2MsgSchema("nav_msgs/msg/Path"), std::runtime_error);
  EXPECT_THROW(ros::Ros2MsgSchema("Odometry"), std::runtime_error);
}

TEST(TimeTest, SplitsNanosecondsAndRejectsOverflow) {
  const ros::Time t = ros::TimeFromNanoseconds(12'345'678'901);
  EXPECT_EQ(t.sec, 12);
  EXPECT_EQ(t.nanosec, 345'678'901u);
  const ros::Time negative = ros::TimeFromNanoseconds(-1);
  EXPECT_EQ(negative.sec, -1);
  EXPECT_EQ(negative.nanosec, 999'999'999u);
  EXPECT_THROW(ros::TimeFromNanoseconds(int64_t{1} << 62), std::runtime_error);
}

}  // namespace
}  // namespace wb
