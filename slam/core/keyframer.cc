#include "slam/core/keyframer.h"

#include <cmath>

#include "common/option_rules.h"

namespace wb {

bool KeyframerOptions::IsValid(std::string* why) const {
  return RequirePositive(keyframe_distance_m, "keyframe_distance_m", why) &&
         RequirePositive(keyframe_rotation_rad, "keyframe_rotation_rad", why) &&
         RequirePositive(node_voxel_m, "node_voxel_m", why);
}

namespace core {

Keyframer::Keyframer(const KeyframerOptions& options) : options_(options), node_tips_(options.node_voxel_m) {}

Se2 Keyframer::Advance(const Se2& T_odom_robot) {
  const Se2 step = started_ ? last_odom_.inverse() * T_odom_robot : Se2{};
  started_ = true;
  travel_m_ += step.translation().norm();
  last_odom_ = T_odom_robot;
  return step;
}

bool Keyframer::NodeDue(double node_travel_m, const Se2& T_odom_node, const Se2& T_odom_robot) const {
  const Se2 T_node_robot = T_odom_node.inverse() * T_odom_robot;
  return travel_m_ - node_travel_m >= options_.keyframe_distance_m ||
         std::abs(T_node_robot.yaw_rad) >= options_.keyframe_rotation_rad;
}

void Keyframer::AddContacts(const Eigen::Isometry3d& T_odom_node, const Eigen::Isometry3d& T_odom_robot, double scale,
                            const std::vector<TipObservation>& contacts) {
  Eigen::Isometry3d T_node_robot = T_odom_node.inverse() * T_odom_robot;
  T_node_robot.translation().head<2>() *= scale;
  for (const TipObservation& tip : contacts) node_tips_.Insert(T_node_robot * tip.tip_robot_m);
}

}  // namespace core
}  // namespace wb
