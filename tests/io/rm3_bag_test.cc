// Reading a robot's bag: the driver's values back to raw readings, and what Rm3BagReader accepts
// and refuses, on small bags written here.

#include "io/rm3_bag.h"

#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "io/mcap_writer.h"
#include "io/ros_messages.h"

namespace wb {
namespace {

ros::Whisker Entry(int row, int col, std::array<float, 3> values, bool has_error = false) {
  ros::Whisker w;
  w.pos.row_num = static_cast<uint8_t>(row);
  w.pos.col_num = static_cast<uint8_t>(col);
  w.pos.offset_y = row % 2 ? -0.5f : 0.0f;
  w.has_error = has_error;
  w.x = values[0];
  w.y = values[1];
  w.z = values[2];
  return w;
}

ros::WhiskerArray Array(int64_t stamp_ns, std::vector<ros::Whisker> whiskers, uint8_t num_mux = 8) {
  ros::WhiskerArray a;
  a.header.stamp = ros::TimeFromNanoseconds(stamp_ns);
  a.num_mux = num_mux;
  a.num_sensors = 8;
  a.representation = "Spherical";
  a.whiskers = std::move(whiskers);
  return a;
}

// A bag of a robot driving 1 m along x in 1 s: odometry and IMU every 10 ms, ArUco truth every
// 100 ms, and the arrays the test gives; `whiskers_type` lets a test put another type on /whiskers.
struct SmallBag {
  std::vector<ros::WhiskerArray> arrays;
  std::string whiskers_type = std::string(ros::WhiskerArray::kTypeName);
  int64_t imu_stamp_step_ns = 10'000'000;

  std::string Write(const std::string& name) const {
    const std::string path = ::testing::TempDir() + "/" + name;
    std::ofstream file(path, std::ios::binary);
    McapWriterOptions options;
    options.library = "rm3_bag_test";
    McapWriter mcap(file, options);
    const auto channel = [&](const std::string& topic, std::string_view type) {
      return mcap.AddChannel(mcap.AddSchema(type, "ros2msg", ros::Ros2MsgSchema(type)), topic, "cdr");
    };
    const uint16_t whiskers = whiskers_type == ros::WhiskerArray::kTypeName
                                  ? channel("/whiskers", ros::WhiskerArray::kTypeName)
                                  : mcap.AddChannel(mcap.AddSchema(whiskers_type, "ros2msg", "string data\n"),
                                                    "/whiskers", "cdr");
    const uint16_t odometry = channel("/odometry/wheels", ros::Odometry::kTypeName);
    const uint16_t imu = channel("/imu/data", ros::Imu::kTypeName);
    const uint16_t truth = channel("/aruco/pose", ros::PoseStamped::kTypeName);
    uint32_t sequence = 0;
    for (int64_t t = 0; t <= 1'000'000'000; t += 10'000'000) {
      ros::Odometry o;
      o.header = {ros::TimeFromNanoseconds(t), "odom"};
      o.child_frame_id = "base_link";
      o.pose.pose.position.x = t * 1e-9;
      o.pose.pose.orientation.w = 1;
      mcap.Write(odometry, sequence++, t, t, ros::SerializeMessage(o));
      ros::Imu i;
      i.header = {ros::TimeFromNanoseconds(t * imu_stamp_step_ns / 10'000'000), "base_link"};
      i.orientation.w = 1;
      i.angular_velocity.z = 0.01 * (t / 10'000'000);
      mcap.Write(imu, sequence++, t, t, ros::SerializeMessage(i));
      if (t % 100'000'000 == 0) {
        ros::PoseStamped p;
        p.header = {ros::TimeFromNanoseconds(t), "world"};
        p.pose.position = {2.0 + t * 1e-9, 3.0, 0.0};
        p.pose.orientation.w = 1;
        mcap.Write(truth, sequence++, t, t, ros::SerializeMessage(p));
      }
    }
    for (const ros::WhiskerArray& a : arrays) {
      const int64_t t = ros::NanosecondsFromTime(a.header.stamp);
      mcap.Write(whiskers, sequence++, static_cast<uint64_t>(t), static_cast<uint64_t>(t), ros::SerializeMessage(a));
    }
    mcap.Finish();
    return path;
  }
};

Rm3BagTopics BagTopics() { return {"/whiskers", "/odometry/wheels", "/imu/data", "/aruco/pose"}; }

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(Rm3ReadingFromValues, UndoesTheDriversSphericalAndCartesianValuesToTheSameLsb) {
  for (int x = -2048; x < 2048; x += 173) {
    for (int y = -2048; y < 2048; y += 211) {
      for (int z = 1; z < 2048; z += 157) {
        const std::array<int16_t, 3> reading{static_cast<int16_t>(x), static_cast<int16_t>(y), static_cast<int16_t>(z)};
        for (Rm3Representation r : {Rm3Representation::kSpherical, Rm3Representation::kCartesian}) {
          ASSERT_EQ(Rm3ReadingFromValues(Rm3WhiskerValues(reading, r), r), reading)
              << Rm3RepresentationName(r) << " " << x << " " << y << " " << z;
        }
      }
    }
  }
}

TEST(Rm3UnfoldCartesian, TurnsAReportedFieldBackWhereTheDriverNegatedItAndLeavesItElsewhere) {
  const std::array<int16_t, 3> previous{900, -300, 40};
  const std::array<int16_t, 3> negated_z{930, -310, -20};  // the true field: its z went below 0
  const auto reported = Rm3ReadingFromValues(Rm3WhiskerValues(negated_z, Rm3Representation::kCartesian),
                                             Rm3Representation::kCartesian);
  ASSERT_EQ(reported, (std::array<int16_t, 3>{-930, 310, 20}));
  EXPECT_EQ(Rm3UnfoldCartesian(reported, previous), negated_z);
  const std::array<int16_t, 3> positive_z{880, -290, 60};
  EXPECT_EQ(Rm3UnfoldCartesian(positive_z, previous), positive_z);
}

TEST(Rm3BagReader, ReadsTheOdometryTheImuTheTruthAndEachArraysWhiskersByRowAndColumn) {
  SmallBag bag;
  const std::array<int16_t, 3> reading{120, -40, 500};
  const auto values = Rm3WhiskerValues(reading, Rm3Representation::kSpherical);
  bag.arrays = {Array(0, {Entry(0, 0, values), Entry(3, 5, values, true)}), Array(50'000'000, {Entry(7, 7, values)})};
  const Rm3BagReader reader(bag.Write("rm3_bag_reads.mcap"), BagTopics());
  EXPECT_EQ(reader.odometry().size(), 101u);
  EXPECT_EQ(reader.imu().size(), 101u);
  ASSERT_EQ(reader.truth().size(), 11u);
  EXPECT_DOUBLE_EQ(reader.truth()[10].T_parent_child.translation().x(), 3.0);
  EXPECT_DOUBLE_EQ(reader.imu()[5].gyro_radps.z(), 0.05);
  std::vector<Rm3WhiskerScan> scans;
  EXPECT_EQ(reader.ForEachScan([&](const Rm3WhiskerScan& s) { scans.push_back(s); }), 2u);
  ASSERT_EQ(scans.size(), 2u);
  EXPECT_EQ(scans[0].present.count(), 2u);
  EXPECT_TRUE(scans[0].present.test(WhiskerIndex(3, 5)));
  EXPECT_TRUE(scans[0].has_error.test(WhiskerIndex(3, 5)));
  EXPECT_EQ(scans[0].reading_lsb[0], reading);
  EXPECT_EQ(scans[1].reading_lsb[63], reading);
  EXPECT_EQ(scans[1].stamp_ns, 50'000'000);
}

TEST(Rm3BagReader, RefusesAWhiskersTopicOfAnotherTypeNamingTheTopicAndTheSchema) {
  SmallBag bag;
  bag.whiskers_type = "std_msgs/msg/String";
  const std::string path = bag.Write("rm3_bag_string.mcap");
  EXPECT_EQ(ErrorOf([&] { Rm3BagReader(path, BagTopics()); }),
            "RM3 bag '" + path + "': topic /whiskers has schema \"std_msgs/msg/String\" and message encoding \"cdr\": "
            "expected a channel with schema robominer_msgs/msg/WhiskerArray (ros2msg) and cdr messages");
}

TEST(Rm3BagReader, RefusesATopicTheBagDoesNotHave) {
  const std::string path = SmallBag{}.Write("rm3_bag_no_odom.mcap");
  Rm3BagTopics topics = BagTopics();
  topics.odometry = "/odom";
  EXPECT_EQ(ErrorOf([&] { Rm3BagReader(path, topics); }),
            "RM3 bag '" + path + "': no channel on topic /odom: expected a channel with schema nav_msgs/msg/Odometry or "
            "geometry_msgs/msg/PoseStamped (ros2msg) and cdr messages");
}

TEST(Rm3BagReader, RefusesImuStampsThatGoBackwards) {
  SmallBag bag;
  bag.imu_stamp_step_ns = -10'000'000;  // 0, -10 ms, ...: backwards from the second message
  const std::string path = bag.Write("rm3_bag_backwards.mcap");
  EXPECT_EQ(ErrorOf([&] { Rm3BagReader(path, BagTopics()); }),
            "RM3 bag '" + path + "': on /imu/data the stamp -0.01 s follows 0 s: expected header stamps strictly "
            "increasing in file order");
}

TEST(Rm3BagReader, RefusesArraysWhoseStampsGoBackwardsAfterPassingOnTheEarlierOnes) {
  SmallBag bag;
  bag.arrays = {Array(100'000'000, {}), Array(50'000'000, {})};
  const Rm3BagReader reader(bag.Write("rm3_bag_unsorted.mcap"), BagTopics());
  int scans = 0;
  EXPECT_EQ(ErrorOf([&] { reader.ForEachScan([&](const Rm3WhiskerScan&) { ++scans; }); }),
            "RM3 bag '" + reader.path() + "': on /whiskers the stamp 0.050000000000000003 s follows "
            "0.10000000000000001 s: expected header stamps strictly increasing in file order");
  EXPECT_EQ(scans, 1);
}

TEST(Rm3BagReader, RefusesAWhiskerOutsideTheArraysGridAndAWhiskerListedTwice) {
  const std::array<float, 3> values{0, 90, 40};
  SmallBag outside;
  outside.arrays = {Array(0, {Entry(7, 0, values)}, 7)};
  const Rm3BagReader outside_reader(outside.Write("rm3_bag_outside.mcap"), BagTopics());
  EXPECT_EQ(ErrorOf([&] { outside_reader.ForEachScan([](const Rm3WhiskerScan&) {}); }),
            "RM3 bag '" + outside_reader.path() + "': whisker row 7 col 0 on /whiskers at 0 s: expected rows below "
            "num_mux 7 and columns below num_sensors 8");
  SmallBag twice;
  twice.arrays = {Array(0, {Entry(2, 1, values), Entry(2, 1, values)})};
  const Rm3BagReader twice_reader(twice.Write("rm3_bag_twice.mcap"), BagTopics());
  EXPECT_EQ(ErrorOf([&] { twice_reader.ForEachScan([](const Rm3WhiskerScan&) {}); }),
            "RM3 bag '" + twice_reader.path() + "': whisker row 2 col 1 twice on /whiskers at 0 s: expected once");
}

TEST(Rm3BagReader, AcceptsSevenRowsAndNaNValuesOnlyWhereTheDriverFlaggedAnError) {
  const float nan = std::nanf("");
  SmallBag flagged;
  flagged.arrays = {Array(0, {Entry(6, 7, {nan, nan, nan}, true)}, 7)};
  const Rm3BagReader flagged_reader(flagged.Write("rm3_bag_flagged.mcap"), BagTopics());
  EXPECT_EQ(flagged_reader.ForEachScan([](const Rm3WhiskerScan& s) { EXPECT_TRUE(s.has_error.test(55)); }), 1u);
  SmallBag unflagged;
  unflagged.arrays = {Array(0, {Entry(6, 7, {nan, nan, nan})}, 7)};
  const Rm3BagReader unflagged_reader(unflagged.Write("rm3_bag_nan.mcap"), BagTopics());
  EXPECT_EQ(ErrorOf([&] { unflagged_reader.ForEachScan([](const Rm3WhiskerScan&) {}); }),
            "RM3 bag '" + unflagged_reader.path() + "': values of whisker row 6 col 7 on /whiskers at 0 s: expected "
            "finite x, y, z unless has_error is set");
}

TEST(Rm3BagReader, RefusesTheGazeboModelsHingeAnglesWhichAreNoFields) {
  SmallBag gazebo;
  gazebo.arrays = {Array(0, {Entry(0, 0, {0.1f, -0.2f, 0.0f}), Entry(0, 1, {0.0f, 0.0f, 0.0f})})};
  const Rm3BagReader reader(gazebo.Write("rm3_bag_gazebo.mcap"), BagTopics());
  EXPECT_EQ(ErrorOf([&] { reader.ForEachScan([](const Rm3WhiskerScan&) {}); }),
            "RM3 bag '" + reader.path() + "': z = 0 for every whisker on /whiskers at 0 s: expected TLV493D fields "
            "from the RM3's driver (the Gazebo model's hinge angles cannot be replayed)");
}

}  // namespace
}  // namespace wb
