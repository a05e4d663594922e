#pragma once

// Stage 1 of "core": keyframes (pose-graph nodes). The odometry's travel
// decides when a new node is made, and the tips touched while a node is the
// latest are kept in its frame, first per voxel.

#include <string>
#include <vector>

#include "common/fields.h"
#include "slam/estimator.h"
#include "slam/internal/se2.h"
#include "slam/internal/voxel_map.h"

namespace wb {

// Short keyframes, so the correction interpolated between two nodes stays small.
struct KeyframerOptions {
  double keyframe_distance_m = 0.25;   // odometry is accurate over a few decimetres
  double keyframe_rotation_rad = 0.2;  // turning on the spot also makes nodes
  double node_voxel_m = 0.01;          // a dragging tip moves 2 mm per frame

  template <class V>
  void Visit(V& v) {
    v(WB_FIELD(keyframe_distance_m, "travelled odometry distance per node"));
    v(WB_FIELD(keyframe_rotation_rad, "odometry turn that also makes a node"));
    v(WB_FIELD(node_voxel_m, "first tip per voxel of this size within a node"));
  }
  bool IsValid(std::string* why) const;
};

namespace core {

class Keyframer {
 public:
  explicit Keyframer(const KeyframerOptions& options);

  // The odometry motion since the previous frame (none for the first); its
  // length adds to the travel.
  Se2 Advance(const Se2& T_odom_robot);
  // Odometry path length so far.
  double travel_m() const { return travel_m_; }
  // Whether the robot, now at T_odom_robot, is far enough (in travel or turn)
  // from the latest node, made at node_travel_m and T_odom_node, for a new one.
  bool NodeDue(double node_travel_m, const Se2& T_odom_node, const Se2& T_odom_robot) const;

  // The frame's contacts into the latest node, in its frame: the odometry
  // motion from the node, its translation scaled (true per odometry distance).
  void AddContacts(const Eigen::Isometry3d& T_odom_node, const Eigen::Isometry3d& T_odom_robot, double scale,
                   const std::vector<TipObservation>& contacts);
  std::vector<Eigen::Vector3d> NodeTips() const { return node_tips_.Points(); }
  // A new node: no tips yet.
  void StartNode() { node_tips_ = internal::VoxelMap(options_.node_voxel_m); }

 private:
  KeyframerOptions options_;
  bool started_ = false;
  Se2 last_odom_;
  double travel_m_ = 0.0;
  internal::VoxelMap node_tips_;
};

}  // namespace core
}  // namespace wb
