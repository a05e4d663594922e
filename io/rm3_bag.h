#pragma once

// A ROS 2 bag (MCAP, profile ros2, cdr) as the RM3 records it: the whisker driver's
// robominer_msgs/msg/WhiskerArray, the robot's nav_msgs/msg/Odometry and sensor_msgs/msg/Imu on
// topics the user names, and optionally ground truth as geometry_msgs/msg/PoseStamped (the
// thesis's ArUco tracker) or nav_msgs/msg/Odometry (a whiskerbench dataset's
// /ground_truth/odom). Only reading and checking the messages lives here; how they are put
// together into frames is the replay's (replay/rm3_bag_source.h). docs/dataset.md, "Replaying a
// real-robot bag".
//
// Errors are std::runtime_error "RM3 bag '<file>': <what>: expected <what>", naming the topic
// and the stamp where there is one.

#include <Eigen/Geometry>
#include <array>
#include <bitset>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "io/mcap_reader.h"
#include "io/rm3_whiskers.h"
#include "whisker_model/whisker_layout.h"

namespace wb {

// Where the bag keeps what the replay needs.
struct Rm3BagTopics {
  // The driver's topic. The RM3's Gazebo model publishes hinge angles on /WhiskerStates, which
  // ForEachScan refuses: they are not fields.
  std::string whiskers = "/whiskers";
  std::string odometry = "/odom";
  std::string imu = "/imu";
  std::string truth;  // "" when the bag has none

  // False, with the rule broken in *why (when why is not null), for an empty or relative topic name.
  bool IsValid(std::string* why) const;
};

struct BagPose {
  int64_t stamp_ns = 0;  // header stamp
  Eigen::Isometry3d T_parent_child = Eigen::Isometry3d::Identity();
};

struct BagImuSample {
  int64_t stamp_ns = 0;
  Eigen::Vector3d gyro_radps = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_mps2 = Eigen::Vector3d::Zero();
};

// One WhiskerArray: the raw reading each whisker entry stands for, whisker index = row * 8 + col
// (io/rm3_whiskers.h: row = array, col = column).
struct Rm3WhiskerScan {
  int64_t stamp_ns = 0;
  Rm3Representation representation = Rm3Representation::kSpherical;
  std::bitset<kNumWhiskers> present;    // an entry for the whisker is in the array
  std::bitset<kNumWhiskers> has_error;  // the driver flagged it (its reading is not used)
  std::array<std::array<int16_t, 3>, kNumWhiskers> reading_lsb{};  // of present entries without error
};

class Rm3BagReader {
 public:
  // Opens and validates the container, and checks that each named topic exists once with its
  // type (cdr, ros2msg); reads the odometry, IMU and truth messages (they are small) in one pass
  // over the data and checks them: finite, unit quaternions, stamps strictly increasing. Throws
  // std::runtime_error.
  Rm3BagReader(const std::string& path, const Rm3BagTopics& topics);

  const std::string& path() const { return mcap_.path(); }
  const std::string& library() const { return mcap_.header().library; }
  const std::vector<BagPose>& odometry() const { return odometry_; }  // T_odom_robot
  const std::vector<BagImuSample>& imu() const { return imu_; }
  const std::vector<BagPose>& truth() const { return truth_; }  // T_world_robot; empty without

  // Calls 'on_scan' for each WhiskerArray in file order and returns their number; Cartesian
  // readings are unfolded against each unit's previous one (Rm3UnfoldCartesian). Checks each:
  // stamps strictly increasing, representation Spherical or Cartesian, num_mux and num_sensors
  // at most 8, each entry's row below num_mux and column below num_sensors, no whisker twice,
  // finite values. Throws after the earlier scans have been passed on.
  uint64_t ForEachScan(const std::function<void(const Rm3WhiskerScan&)>& on_scan) const;

 private:
  McapReader mcap_;
  Rm3BagTopics topics_;
  uint16_t whiskers_channel_ = 0;
  std::vector<BagPose> odometry_;
  std::vector<BagImuSample> imu_;
  std::vector<BagPose> truth_;
};

}  // namespace wb
