#pragma once

// A planar pose graph solved with Ceres [ceres: examples/slam/pose_graph_2d]: one (x, y, yaw)
// block per node, residual r = S [R(yaw_a)^T (p_b - p_a) - p_ab; yaw_b - yaw_a - yaw_ab]
// with S^T S = information, node 0 held constant (the world frame is the
// odometry frame at the start), an optional Huber loss per edge.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "slam/internal/se2.h"

namespace wb {
namespace internal {

struct PoseGraphEdge {
  int from = 0;
  int to = 0;
  Se2 T_from_to;                                           // measured pose of 'to' in 'from'
  Eigen::Matrix3d information = Eigen::Matrix3d::Identity();  // (x, y, yaw) in the 'from' frame
  double huber_scale = 0.0;                                // > 0: Huber loss on the whitened residual
  int64_t tag = -1;  // the caller's, kept while the edge is as added; -1 once MergeNode re-expressed it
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
  // Replaces the measurement of edge 'index' (an index into edges()).
  void set_measurement(size_t index, const Se2& T_from_to) { edges_.at(index).T_from_to = T_from_to; }

  // Folds 'node' into 'into', as a reduced pose graph does when the robot
  // revisits mapped ground (Johannsson et al., ICRA 2013): every edge of 'node'
  // is re-expressed on 'into' through their current relative pose, whose
  // covariance (in 'into's frame; zero: exact) adds to the edge's, carried
  // into the new frame. A re-expressed edge
  // that would join 'into' to itself is dropped; one with the same ends,
  // direction and loss as an untagged edge is fused into it (information-
  // weighted), so repeated passes do not add edges; tagged edges stay as the
  // caller may rewrite them (set_measurement). Then 'node'
  // is removed: nodes after it move down by one. Node 0 cannot be merged.
  void MergeNode(int node, int into, const Eigen::Matrix3d& offset_covariance = Eigen::Matrix3d::Zero());

  // Removes a node on a plain chain, joined by exactly two edges without a
  // loss, a -> node -> b: they become one edge a -> b whose measurement is
  // their composition and whose covariance is theirs carried into a's frame
  // (the node marginalised out, to first order). No current pose is used.
  // Returns false, changing nothing, if the node is not such a link (or is node 0).
  bool RemoveChainNode(int node);

 private:
  // Takes 'edges' (none touching 'node') as the graph's and removes 'node', renumbering.
  void EraseNode(int node, std::vector<PoseGraphEdge> edges);

  std::vector<Se2> poses_;
  std::vector<PoseGraphEdge> edges_;
};

}  // namespace internal
}  // namespace wb
