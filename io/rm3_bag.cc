#include "io/rm3_bag.h"

#include <cmath>
#include <optional>
#include <stdexcept>
#include <string_view>

#include "common/option_rules.h"
#include "io/internal/dataset_reading.h"
#include "io/ros_messages.h"

namespace wb {
namespace {

[[noreturn]] void Fail(const std::string& path, const std::string& what, const std::string& expected) {
  throw std::runtime_error("RM3 bag '" + path + "': " + what + ": expected " + expected);
}

std::string StampText(int64_t stamp_ns) { return internal::NumberText(static_cast<double>(stamp_ns) * 1e-9) + " s"; }

// The one channel on `topic` with a schema of one of `types`; returns its id and the type found.
uint16_t ChannelOf(const McapReader& mcap, const std::string& topic, const std::vector<std::string_view>& types,
                   std::string_view* type) {
  std::string expected = "a channel with schema ";
  for (size_t i = 0; i < types.size(); ++i) expected += (i ? " or " : "") + std::string(types[i]);
  expected += " (ros2msg) and cdr messages";
  const McapChannel* channel = nullptr;
  for (const auto& [id, c] : mcap.channels()) {
    if (c.topic != topic) continue;
    if (channel != nullptr) Fail(mcap.path(), "several channels on topic " + topic, "one");
    channel = &c;
  }
  if (channel == nullptr) Fail(mcap.path(), "no channel on topic " + topic, expected);
  const auto schema = mcap.schemas().find(channel->schema_id);
  const std::string schema_name = schema == mcap.schemas().end() ? "" : schema->second.name;
  for (std::string_view t : types) {
    if (schema_name == t && schema->second.encoding == "ros2msg" && channel->message_encoding == "cdr") {
      *type = t;
      return channel->id;
    }
  }
  Fail(mcap.path(), "topic " + topic + " has schema \"" + schema_name + "\" and message encoding \"" +
                        channel->message_encoding + "\"",
       expected);
}

// Decodes `data` as Msg, naming the topic and the message's log time on a decoding error.
template <typename Msg>
Msg Decode(const std::string& path, const std::string& topic, const McapMessage& m) {
  try {
    return ros::DeserializeMessage<Msg>(m.data);
  } catch (const std::exception& e) {
    Fail(path, "undecodable " + std::string(Msg::kTypeName) + " on " + topic + " at log time " +
                   StampText(static_cast<int64_t>(m.log_time_ns)) + " (" + e.what() + ")",
         "a CDR message of that type");
  }
}

Eigen::Isometry3d PoseOf(const std::string& path, const std::string& where, const ros::Pose& p) {
  const auto rotation = internal::RotationOf(p.orientation.x, p.orientation.y, p.orientation.z, p.orientation.w);
  if (!rotation) Fail(path, "orientation of " + where, "a finite unit quaternion");
  if (!std::isfinite(p.position.x) || !std::isfinite(p.position.y) || !std::isfinite(p.position.z)) {
    Fail(path, "position of " + where, "finite values");
  }
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = *rotation;
  T.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  return T;
}

void CheckIncreasing(const std::string& path, const std::string& topic, int64_t previous_ns, int64_t stamp_ns) {
  if (stamp_ns <= previous_ns) {
    Fail(path, "on " + topic + " the stamp " + StampText(stamp_ns) + " follows " + StampText(previous_ns),
         "header stamps strictly increasing in file order");
  }
}

// The pose of one Odometry or PoseStamped message (`type`), appended to `poses` in file order.
void AddPose(const std::string& path, const std::string& topic, std::string_view type, const McapMessage& m,
             std::vector<BagPose>* poses) {
  ros::Header header;
  ros::Pose pose;
  if (type == ros::Odometry::kTypeName) {
    const auto odometry = Decode<ros::Odometry>(path, topic, m);
    header = odometry.header;
    pose = odometry.pose.pose;
  } else {
    const auto stamped = Decode<ros::PoseStamped>(path, topic, m);
    header = stamped.header;
    pose = stamped.pose;
  }
  const int64_t stamp_ns = ros::NanosecondsFromTime(header.stamp);
  if (!poses->empty()) CheckIncreasing(path, topic, poses->back().stamp_ns, stamp_ns);
  poses->push_back({stamp_ns, PoseOf(path, topic + " at " + StampText(stamp_ns), pose)});
}

// The sample of one Imu message, appended to `samples` in file order.
void AddImu(const std::string& path, const std::string& topic, const McapMessage& m,
            std::vector<BagImuSample>* samples) {
  const auto imu = Decode<ros::Imu>(path, topic, m);
  BagImuSample s;
  s.stamp_ns = ros::NanosecondsFromTime(imu.header.stamp);
  s.gyro_radps = {imu.angular_velocity.x, imu.angular_velocity.y, imu.angular_velocity.z};
  s.accel_mps2 = {imu.linear_acceleration.x, imu.linear_acceleration.y, imu.linear_acceleration.z};
  if (!s.gyro_radps.allFinite() || !s.accel_mps2.allFinite()) {
    Fail(path, "angular velocity or acceleration on " + topic + " at " + StampText(s.stamp_ns), "finite values");
  }
  if (!samples->empty()) CheckIncreasing(path, topic, samples->back().stamp_ns, s.stamp_ns);
  samples->push_back(s);
}

Rm3WhiskerScan ScanOf(const std::string& path, const std::string& topic, const ros::WhiskerArray& array) {
  Rm3WhiskerScan scan;
  scan.stamp_ns = ros::NanosecondsFromTime(array.header.stamp);
  const std::string where = topic + " at " + StampText(scan.stamp_ns);
  if (array.representation == "Spherical") {
    scan.representation = Rm3Representation::kSpherical;
  } else if (array.representation == "Cartesian") {
    scan.representation = Rm3Representation::kCartesian;
  } else {
    Fail(path, "representation \"" + array.representation + "\" on " + where,
         "\"Spherical\" or \"Cartesian\" (the driver's two)");
  }
  if (array.num_mux > kNumArrays || array.num_sensors > kWhiskersPerArray) {
    Fail(path, std::to_string(array.num_mux) + " multiplexers of " + std::to_string(array.num_sensors) +
                   " sensors on " + where,
         "at most 8 of 8 (the RM3's grid)");
  }
  bool any_field = false;
  int readings = 0;
  for (const ros::Whisker& w : array.whiskers) {
    const std::string entry = "row " + std::to_string(w.pos.row_num) + " col " + std::to_string(w.pos.col_num);
    if (w.pos.row_num >= array.num_mux || w.pos.col_num >= array.num_sensors) {
      Fail(path, "whisker " + entry + " on " + where,
           "rows below num_mux " + std::to_string(array.num_mux) + " and columns below num_sensors " +
               std::to_string(array.num_sensors));
    }
    const int whisker = WhiskerIndex(w.pos.row_num, w.pos.col_num);
    if (scan.present.test(static_cast<size_t>(whisker))) Fail(path, "whisker " + entry + " twice on " + where, "once");
    scan.present.set(static_cast<size_t>(whisker));
    if (w.has_error) {
      scan.has_error.set(static_cast<size_t>(whisker));
      continue;
    }
    if (!std::isfinite(w.x) || !std::isfinite(w.y) || !std::isfinite(w.z)) {
      Fail(path, "values of whisker " + entry + " on " + where, "finite x, y, z unless has_error is set");
    }
    scan.reading_lsb[static_cast<size_t>(whisker)] = Rm3ReadingFromValues({w.x, w.y, w.z}, scan.representation);
    any_field = any_field || w.z != 0;
    ++readings;
  }
  // Field magnitude (Spherical) or its z (Cartesian) is never exactly 0 on a working magnet; the RM3's
  // Gazebo model publishes hinge angles with z = 0 [rm3-ros: rm3_gazebo/whisker_state_publisher.py].
  if (readings > 0 && !any_field) {
    Fail(path, "z = 0 for every whisker on " + where,
         "TLV493D fields from the RM3's driver (the Gazebo model's hinge angles cannot be replayed)");
  }
  return scan;
}

}  // namespace

bool Rm3BagTopics::IsValid(std::string* why) const {
  const auto absolute = [](const std::string& topic) { return !topic.empty() && topic.front() == '/'; };
  return Require(absolute(whiskers), "the whiskers topic must be an absolute topic name, got '" + whiskers + "'", why) &&
         Require(absolute(odometry), "the odometry topic must be an absolute topic name, got '" + odometry + "'", why) &&
         Require(absolute(imu), "the IMU topic must be an absolute topic name, got '" + imu + "'", why) &&
         Require(truth.empty() || absolute(truth),
                 "the truth topic must be an absolute topic name or none, got '" + truth + "'", why);
}

Rm3BagReader::Rm3BagReader(const std::string& path, const Rm3BagTopics& topics) : mcap_(path), topics_(topics) {
  std::string why;
  if (!topics.IsValid(&why)) throw std::invalid_argument("RM3 bag: " + why);
  if (mcap_.header().profile != "ros2") Fail(path, "MCAP profile is \"" + mcap_.header().profile + "\"", "\"ros2\"");
  std::string_view type, odometry_type, truth_type;
  whiskers_channel_ = ChannelOf(mcap_, topics.whiskers, {ros::WhiskerArray::kTypeName}, &type);
  const std::vector<std::string_view> pose_types = {ros::Odometry::kTypeName, ros::PoseStamped::kTypeName};
  const uint16_t odometry_channel = ChannelOf(mcap_, topics.odometry, pose_types, &odometry_type);
  const uint16_t imu_channel = ChannelOf(mcap_, topics.imu, {ros::Imu::kTypeName}, &type);
  const bool has_truth = !topics.truth.empty();
  const uint16_t truth_channel = has_truth ? ChannelOf(mcap_, topics.truth, pose_types, &truth_type) : 0;
  mcap_.ForEachMessage([&](const McapMessage& m) {
    if (m.channel_id == odometry_channel) AddPose(path, topics.odometry, odometry_type, m, &odometry_);
    if (m.channel_id == imu_channel) AddImu(path, topics.imu, m, &imu_);
    if (has_truth && m.channel_id == truth_channel) AddPose(path, topics.truth, truth_type, m, &truth_);
  });
  const auto require_messages = [&](bool empty, const std::string& topic) {
    if (empty) Fail(path, "no message on " + topic, "at least one");
  };
  require_messages(odometry_.empty(), topics.odometry);
  require_messages(imu_.empty(), topics.imu);
  if (has_truth) require_messages(truth_.empty(), topics.truth);
}

uint64_t Rm3BagReader::ForEachScan(const std::function<void(const Rm3WhiskerScan&)>& on_scan) const {
  uint64_t scans = 0;
  int64_t previous_ns = 0;
  std::array<std::optional<std::array<int16_t, 3>>, kNumWhiskers> last_lsb;  // for Rm3UnfoldCartesian
  mcap_.ForEachMessage([&](const McapMessage& m) {
    if (m.channel_id != whiskers_channel_) return;
    Rm3WhiskerScan scan = ScanOf(path(), topics_.whiskers, Decode<ros::WhiskerArray>(path(), topics_.whiskers, m));
    for (size_t w = 0; w < kNumWhiskers; ++w) {
      if (!scan.present.test(w) || scan.has_error.test(w)) continue;
      if (scan.representation == Rm3Representation::kCartesian && last_lsb[w]) {
        scan.reading_lsb[w] = Rm3UnfoldCartesian(scan.reading_lsb[w], *last_lsb[w]);
      }
      last_lsb[w] = scan.reading_lsb[w];
    }
    if (scans > 0) CheckIncreasing(path(), topics_.whiskers, previous_ns, scan.stamp_ns);
    previous_ns = scan.stamp_ns;
    ++scans;
    on_scan(scan);
  });
  if (scans == 0) Fail(path(), "no message on " + topics_.whiskers, "at least one WhiskerArray");
  return scans;
}

}  // namespace wb
