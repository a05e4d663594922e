#include "io/dataset_writer.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "io/internal/dataset_format.h"
#include "io/internal/frame_messages.h"
#include "io/ros_messages.h"

namespace wb {
namespace {

using dataset_format::kReservedMetadataKeys;
using dataset_format::WhiskerFrameId;

using internal::kTransientLocalQos;
using internal::ToPoint;
using internal::ToPose;
using internal::ToQuaternion;
using internal::ToTransformStamped;
using internal::ToVector3;
using internal::WheelOdometry;

// BNO080 gyro and accelerometer covariances [rm3-ros: messages_preparer_for_filtering.py].
constexpr double kGyroVariance = 0.0027;  // (rad/s)^2
constexpr double kAccelVariance = 0.09;   // (m/s^2)^2

// Shortest round-trip decimal text of a number, the same on every run.
std::string NumberText(double value) { return nlohmann::json(value).dump(); }

std::array<double, 9> DiagonalCovariance3(double variance) {
  std::array<double, 9> covariance{};
  covariance[0] = covariance[4] = covariance[8] = variance;
  return covariance;
}

std::string WhiskerLayoutJson(const std::array<WhiskerMount, kNumWhiskers>& mounts) {
  // nlohmann::json objects keep keys sorted, so the text is deterministic.
  nlohmann::json whiskers = nlohmann::json::array();
  for (int i = 0; i < kNumWhiskers; ++i) {
    const Eigen::Isometry3d& T = mounts[i].T_robot_whisker;
    const ros::Quaternion q = ToQuaternion(T.linear());
    whiskers.push_back(
        {{"index", i},
         {"array", ArrayOf(i)},
         {"column", ColumnOf(i)},
         {"frame_id", WhiskerFrameId(i)},
         {"translation_m", {T.translation().x(), T.translation().y(), T.translation().z()}},
         {"rotation_xyzw", {q.x, q.y, q.z, q.w}},
         {"mast_length_m", mounts[i].mast_length_m}});
  }
  return nlohmann::json{{"parent_frame_id", "base_link"}, {"whiskers", whiskers}}.dump();
}

// ------------------------------------------------- one frame's messages

// Ground truth: exact, so all covariances are 0.
ros::Odometry GroundTruthOdometry(const SimFrame& frame, const ros::Time& stamp) {
  ros::Odometry truth;
  truth.header = {stamp, "world"};
  truth.child_frame_id = "base_link_gt";
  truth.pose.pose = ToPose(frame.T_world_robot);
  truth.twist.twist = {ToVector3(frame.v_robot_mps), ToVector3(frame.w_robot_radps)};
  return truth;
}

// IMU: no orientation estimate, marked by covariance[0] = -1 (REP-145).
ros::Imu ImuMessage(const SimFrame& frame, const ros::Time& stamp) {
  ros::Imu imu;
  imu.header = {stamp, "base_link"};
  imu.orientation_covariance[0] = -1;
  imu.angular_velocity = ToVector3(frame.gyro_radps);
  imu.angular_velocity_covariance = DiagonalCovariance3(kGyroVariance);
  imu.linear_acceleration = ToVector3(frame.accel_mps2);
  imu.linear_acceleration_covariance = DiagonalCovariance3(kAccelVariance);
  return imu;
}

ros::JointState ScrewJointStates(const SimFrame& frame, const ros::Time& stamp) {
  ros::JointState screws;
  screws.header = {stamp, ""};  // joint states carry no frame
  screws.name.assign(kScrewNames.begin(), kScrewNames.end());
  screws.position.assign(frame.screw_angle_rad.begin(), frame.screw_angle_rad.end());
  screws.velocity.assign(frame.screw_meas_radps.begin(), frame.screw_meas_radps.end());
  return screws;
}

ros::JointState ScrewCommand(const SimFrame& frame, const ros::Time& stamp) {
  ros::JointState command;
  command.header = {stamp, ""};
  command.name.assign(kScrewNames.begin(), kScrewNames.end());
  command.velocity.assign(frame.screw_cmd_radps.begin(), frame.screw_cmd_radps.end());
  return command;
}

// Two separate trees: odom -> base_link (what the robot believes) and
// world -> base_link_gt (truth); SLAM later adds map -> odom.
ros::TFMessage OdometryTransforms(const SimFrame& frame, const ros::Time& stamp) {
  ros::TFMessage tf;
  tf.transforms.push_back(ToTransformStamped({stamp, "odom"}, "base_link", frame.T_odom_robot));
  tf.transforms.push_back(
      ToTransformStamped({stamp, "world"}, "base_link_gt", frame.T_world_robot));
  return tf;
}

ros::HallReadings HallMessage(const SimFrame& frame, const ros::Time& stamp, float lsb_mT) {
  ros::HallReadings hall;
  hall.header = {stamp, "base_link"};  // each reading is in its own whisker_NN sensor frame
  hall.lsb_mt = lsb_mT;
  for (int i = 0; i < kNumWhiskers; ++i) {
    hall.bx_lsb.push_back(frame.hall_lsb[i][0]);
    hall.by_lsb.push_back(frame.hall_lsb[i][1]);
    hall.bz_lsb.push_back(frame.hall_lsb[i][2]);
  }
  return hall;
}

ros::WhiskerTruth WhiskerTruthMessage(const SimFrame& frame, const ros::Time& stamp) {
  ros::WhiskerTruth whiskers;
  whiskers.header = {stamp, "base_link"};
  for (int i = 0; i < kNumWhiskers; ++i) {
    whiskers.tip_robot.push_back(ToPoint(frame.tip_robot_m[i]));
    whiskers.deflection_x_rad.push_back(static_cast<float>(frame.deflection_rad[i].x()));
    whiskers.deflection_y_rad.push_back(static_cast<float>(frame.deflection_rad[i].y()));
    whiskers.in_contact.push_back(frame.in_contact[i]);
  }
  return whiskers;
}

}  // namespace

DatasetWriter::DatasetWriter(const std::string& final_path, const DatasetInfo& info,
                             const std::string& compression)
    : final_path_(final_path),
      // The pid keeps concurrent runs writing the same dataset apart; only
      // the name differs between runs, never the content.
      temp_path_(final_path + ".partial-" + std::to_string(::getpid())),
      info_(info),
      rm3_whiskers_(info.rm3_representation) {
  if (info_.library.empty()) {
    throw std::runtime_error(
        "DatasetWriter: DatasetInfo::library is empty; expected the writer's "
        "name and version, e.g. \"whiskerbench 0.1.0\"");
  }
  for (const char* key : kReservedMetadataKeys) {
    if (info_.metadata.count(key) != 0) {
      throw std::runtime_error(std::string("DatasetWriter: DatasetInfo::metadata key '") + key +
                               "' is reserved for the writer (docs/dataset.md)");
    }
  }

  std::string why;
  if (!Rm3WhiskersRateIsValid(info_.sensor_rate_hz, &why)) throw std::runtime_error("DatasetWriter: " + why);

  file_.open(temp_path_, std::ios::binary | std::ios::trunc);
  if (!file_) {
    throw std::runtime_error("DatasetWriter: cannot create '" + temp_path_ +
                             "' (temporary file for '" + final_path_ +
                             "'): " + std::strerror(errno));
  }
  try {
    McapWriterOptions options;
    options.library = info_.library;
    options.compression = compression;
    mcap_ = std::make_unique<McapWriter>(file_, options);
    channels_.ground_truth_odom = AddTopic("/ground_truth/odom", ros::Odometry::kTypeName, "");
    channels_.odom = AddTopic("/odom", ros::Odometry::kTypeName, "");
    channels_.imu = AddTopic("/imu", ros::Imu::kTypeName, "");
    channels_.screw_joint_states = AddTopic("/screws/joint_states", ros::JointState::kTypeName, "");
    channels_.screw_command = AddTopic("/screws/command", ros::JointState::kTypeName, "");
    channels_.tf = AddTopic("/tf", ros::TFMessage::kTypeName, "");
    channels_.tf_static = AddTopic("/tf_static", ros::TFMessage::kTypeName, kTransientLocalQos);
    channels_.hall = AddTopic("/whiskers/hall", ros::HallReadings::kTypeName, "");
    channels_.truth = AddTopic("/whiskers/truth", ros::WhiskerTruth::kTypeName, "");
    channels_.rm3_whiskers = AddTopic("/whiskers", ros::WhiskerArray::kTypeName, "");
    WriteMetadata();
  } catch (...) {
    file_.close();
    std::remove(temp_path_.c_str());
    throw;
  }
}

DatasetWriter::~DatasetWriter() {
  if (closed_) return;
  // Interrupted run: drop the partial file, leave the final path alone.
  file_.close();
  std::remove(temp_path_.c_str());
}

uint16_t DatasetWriter::AddTopic(const std::string& topic, std::string_view type_name,
                                 const std::string& qos) {
  auto it = schema_ids_.find(type_name);
  if (it == schema_ids_.end()) {
    const uint16_t id = mcap_->AddSchema(type_name, "ros2msg", ros::Ros2MsgSchema(type_name));
    it = schema_ids_.emplace(std::string(type_name), id).first;
  }
  return mcap_->AddChannel(it->second, topic, "cdr", {{"offered_qos_profiles", qos}});
}

void DatasetWriter::WriteMetadata() {
  std::map<std::string, std::string> entries = info_.metadata;
  entries["format_version"] = std::to_string(dataset_format::kVersion);
  entries["seed"] = std::to_string(info_.seed);
  entries["track"] = info_.track;
  entries["loops"] = std::to_string(info_.loops);
  entries["sensor_rate_hz"] = NumberText(info_.sensor_rate_hz);
  entries["library"] = info_.library;
  entries["hall_lsb_mT"] = NumberText(info_.hall_lsb_mT);
  entries["whisker_layout"] = WhiskerLayoutJson(info_.mounts);
  mcap_->AddMetadata("whiskerbench", entries);
}

template <typename Msg>
void DatasetWriter::Publish(uint16_t channel_id, int64_t stamp_ns, const Msg& msg) {
  // log_time = publish_time = header stamp (docs/dataset.md).
  const auto time_ns = static_cast<uint64_t>(stamp_ns);
  mcap_->Write(channel_id, next_sequence_[channel_id]++, time_ns, time_ns,
               ros::SerializeMessage(msg));
}

void DatasetWriter::WriteStaticTransforms(int64_t stamp_ns) {
  ros::TFMessage tf_static;
  const ros::Header header{ros::TimeFromNanoseconds(stamp_ns), "base_link"};
  for (int i = 0; i < kNumWhiskers; ++i) {
    tf_static.transforms.push_back(
        ToTransformStamped(header, WhiskerFrameId(i), info_.mounts[i].T_robot_whisker));
  }
  Publish(channels_.tf_static, stamp_ns, tf_static);
}

void DatasetWriter::Write(const SimFrame& frame) {
  if (closed_)
    throw std::runtime_error("DatasetWriter::Write: '" + final_path_ + "' is already closed");
  if (frame.stamp_ns < 0 || (last_stamp_ns_ && frame.stamp_ns < *last_stamp_ns_)) {
    throw std::runtime_error("DatasetWriter::Write: frame stamp " + std::to_string(frame.stamp_ns) +
                             " ns; expected >= 0 and >= the previous stamp " +
                             std::to_string(last_stamp_ns_.value_or(0)) + " ns");
  }
  const int64_t t = frame.stamp_ns;
  const ros::Time stamp = ros::TimeFromNanoseconds(t);
  if (!last_stamp_ns_) WriteStaticTransforms(t);
  last_stamp_ns_ = t;

  Publish(channels_.ground_truth_odom, t, GroundTruthOdometry(frame, stamp));
  Publish(channels_.odom, t, WheelOdometry(frame, stamp));
  Publish(channels_.imu, t, ImuMessage(frame, stamp));
  Publish(channels_.screw_joint_states, t, ScrewJointStates(frame, stamp));
  Publish(channels_.screw_command, t, ScrewCommand(frame, stamp));
  Publish(channels_.tf, t, OdometryTransforms(frame, stamp));
  Publish(channels_.hall, t, HallMessage(frame, stamp, info_.hall_lsb_mT));
  Publish(channels_.truth, t, WhiskerTruthMessage(frame, stamp));
  // The driver's cycle: the frames on its 50 ms steps (every frame period divides 50 ms, checked above).
  if (t % kRm3WhiskersPeriodNs == 0) Publish(channels_.rm3_whiskers, t, rm3_whiskers_.Build(stamp, frame.hall_lsb));
}

void DatasetWriter::Close() {
  if (closed_)
    throw std::runtime_error("DatasetWriter::Close: '" + final_path_ + "' is already closed");
  mcap_->Finish();
  file_.close();
  if (file_.fail()) {
    throw std::runtime_error("DatasetWriter::Close: writing '" + temp_path_ +
                             "' failed: " + std::strerror(errno));
  }
  // rename() replaces the final path atomically (POSIX), so readers see
  // either the old file or the complete new one.
  if (std::rename(temp_path_.c_str(), final_path_.c_str()) != 0) {
    throw std::runtime_error("DatasetWriter::Close: cannot rename '" + temp_path_ + "' to '" +
                             final_path_ + "': " + std::strerror(errno));
  }
  closed_ = true;
}

}  // namespace wb
