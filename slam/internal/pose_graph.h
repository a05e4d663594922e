#pragma once

// A planar pose graph solved with Ceres (slam.md section 7.1): one (x, y, yaw)
// block per node, residual r = S [R(yaw_a)^T (p_b - p_a) - p_ab; yaw_b - yaw_a - yaw_ab]
// with S^T S = information, node 0 held constant (the world frame is the
// odometry frame at the start), an optional Huber loss per edge.

#include <Eigen/Core>
#include <vector>

#include "slam/se2.h"

namespace wb {
namespace internal {

struct PoseGraphEdge {
  int from = 0;
  int to = 0;
  Se2 T_from_to;                                           // measured pose of 'to' in 'from'
  Eigen::Matrix3d information = Eigen::Matrix3d::Identity();  // (x, y, yaw) in the 'from' frame
  double huber_scale = 0.0;                                // > 0: Huber loss on the whitened residual
};

class PoseGraph2d {
 public:
  int AddNode(const Se2& T_world_node);
  void AddEdge(const PoseGraphEdge& edge);
  // Levenberg-Marquardt from the current poses, one thread; returns whether
  // the solver reported a usable solution (the poses are kept otherwise).
  bool Optimise(int max_iterations);

  int size() const { return static_cast<int>(poses_.size()); }
  const Se2& pose(int node) const { return poses_[static_cast<size_t>(node)]; }
  void set_pose(int node, const Se2& T_world_node) { poses_[static_cast<size_t>(node)] = T_world_node; }
  const std::vector<PoseGraphEdge>& edges() const { return edges_; }
  // Replaces the measurement of edge 'index' (in AddEdge order).
  void set_measurement(size_t index, const Se2& T_from_to) { edges_.at(index).T_from_to = T_from_to; }

 private:
  std::vector<Se2> poses_;
  std::vector<PoseGraphEdge> edges_;
};

}  // namespace internal
}  // namespace wb
