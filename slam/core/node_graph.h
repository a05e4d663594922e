#pragma once

// The core's pose graph and its record of each node (a keyframe): what every
// stage reads and the estimator changes. nodes[k] is graph node k; nodes
// [0, decided_live) are the map's (kept when they left the live window), the
// rest the live window, in creation (id) order.

#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "slam/internal/pose_graph.h"
#include "slam/internal/se2.h"
#include "slam/place_recognition/place_recognition.h"

namespace wb {
namespace core {

struct Node {
  int64_t id = 0;  // creation order; also the tag of its odometry edge in the pose graph
  Se2 T_odom_node;
  Se2 T_previous_node;     // raw odometry motion from the previous node
  bool reversing = false;  // driven backwards (odometry motion from the previous node)
  bool placed = false;     // in a scan that closed a loop: registered against an earlier pass
  Eigen::Isometry3d T_odom_node_3d = Eigen::Isometry3d::Identity();
  double travel_m = 0.0;  // odometry path length at the node
  double yaw_adjust_rad = 0.0;  // heading drift added to the motion from the previous node
  int64_t stamp_ns = 0;
  int first_frame = 0;
  // Contacts while the node was the latest, in its frame: records
  // [tips_first, tips_first + tips_count) of the core's tip store.
  size_t tips_first = 0;
  size_t tips_count = 0;
  // With place recognition on: the super template of the window ending at the
  // node's first frame, and whether the whiskers touched anything in that frame.
  SuperTemplate place_template;
  bool place_touching = false;
};

// A node that left the live window (merge_lag_m behind the robot), in
// creation order: its pose is from now on T_world_host * T_host_node, with
// the host itself if it was kept, else the earlier pass's node it was merged into.
struct DecidedNode {
  int64_t id = 0;
  int first_frame = 0;
  Se2 T_odom_node;
  int64_t host_id = 0;
  Se2 T_host_node;
  size_t tips_first = 0;
  size_t tips_count = 0;
};

struct NodeGraph {
  std::vector<Node> nodes;
  internal::PoseGraph2d graph;
  size_t decided_live = 0;  // nodes[0, decided_live) are the map's; the rest is the live window

  // The node with this id (nodes is in id order); throws std::logic_error if it was merged away.
  int IndexOf(int64_t id) const;
  // World-from-odometry correction at node k.
  Se2 Correction(int k) const;
  // A decided node's pose in 'poses' (this graph or a copy of it): its host's, then its offset from the host.
  Se2 DecidedPose(const internal::PoseGraph2d& poses, int64_t host_id, const Se2& T_host_node) const;
  // Sets the odometry edges of 'poses' still as made (tagged with their node's
  // id; a merge re-expressed the others) to the motions at this scale.
  void RescaleOdometryEdges(double scale, internal::PoseGraph2d* poses) const;
};

// Odometry motion with its translation scaled by 'scale' (true per odometry distance).
inline Se2 Scaled(const Se2& T, double scale) { return {scale * T.x_m, scale * T.y_m, T.yaw_rad}; }

// The odometry edge's measurement into 'node': its odometry motion, scaled,
// with the heading drift expected when it was made.
Se2 OdometryMotion(const Node& node, double scale);

}  // namespace core
}  // namespace wb
