#pragma once

// What DatasetReader's parts share (dataset_reader.cc, dataset_header.cc,
// frame_assembler.cc): the topic table and the checks of stored values.

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <string_view>

#include "io/ros_messages.h"

namespace wb::internal {

// | |q| - 1 | accepted: DatasetWriter stores normalised quaternions, so this
// only catches garbage (e.g. fields in the wrong order).
constexpr double kQuaternionNormTolerance = 1e-9;

// Topic table, per-frame topics first in the writer's order; /tf_static last.
enum Topic : int {
  kGroundTruthOdom,
  kOdom,
  kImu,
  kScrewJointStates,
  kScrewCommand,
  kTf,
  kHall,
  kTruth,
  kTfStatic,
  kNumTopics
};
constexpr int kNumPerFrameTopics = kTfStatic;

struct TopicSpec {
  const char* name;
  std::string_view type;
};
constexpr std::array<TopicSpec, kNumTopics> kTopics = {{
    {"/ground_truth/odom", ros::Odometry::kTypeName},
    {"/odom", ros::Odometry::kTypeName},
    {"/imu", ros::Imu::kTypeName},
    {"/screws/joint_states", ros::JointState::kTypeName},
    {"/screws/command", ros::JointState::kTypeName},
    {"/tf", ros::TFMessage::kTypeName},
    {"/whiskers/hall", ros::HallReadings::kTypeName},
    {"/whiskers/truth", ros::WhiskerTruth::kTypeName},
    {"/tf_static", ros::TFMessage::kTypeName},
}};

// Every digit of a double (%.17g), for error texts.
inline std::string NumberText(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

// Rotation of a stored quaternion, or nullopt unless finite and unit.
inline std::optional<Eigen::Matrix3d> RotationOf(double x, double y, double z, double w) {
  if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z) || !std::isfinite(w))
    return std::nullopt;
  const Eigen::Quaterniond q(w, x, y, z);
  if (std::abs(q.norm() - 1) > kQuaternionNormTolerance) return std::nullopt;
  return q.toRotationMatrix();
}

}  // namespace wb::internal
