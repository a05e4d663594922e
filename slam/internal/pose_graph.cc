#include "slam/internal/pose_graph.h"

#include <ceres/ceres.h>

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <stdexcept>
#include <string>

namespace wb {
namespace internal {

namespace {

class Se2ErrorTerm {
 public:
  Se2ErrorTerm(const Se2& T_ab, const Eigen::Matrix3d& sqrt_information)
      : T_ab_(T_ab), sqrt_information_(sqrt_information) {}

  template <typename T>
  bool operator()(const T* const a, const T* const b, T* residual) const {
    const T cos_a = ceres::cos(a[2]);
    const T sin_a = ceres::sin(a[2]);
    const T dx = b[0] - a[0];
    const T dy = b[1] - a[1];
    const T d_yaw = b[2] - a[2] - T(T_ab_.yaw_rad);
    Eigen::Matrix<T, 3, 1> r;
    r(0) = cos_a * dx + sin_a * dy - T(T_ab_.x_m);
    r(1) = -sin_a * dx + cos_a * dy - T(T_ab_.y_m);
    r(2) = ceres::atan2(ceres::sin(d_yaw), ceres::cos(d_yaw));  // wrapped, Jet-safe
    const Eigen::Matrix<T, 3, 1> whitened = sqrt_information_.template cast<T>() * r;
    for (int i = 0; i < 3; ++i) residual[i] = whitened(i);
    return true;
  }

 private:
  Se2 T_ab_;
  Eigen::Matrix3d sqrt_information_;
};

// Covariances of relative poses, with the error convention of the residual:
// translation error in the first frame, then yaw error.

// Of A * B, from those of A (in A's parent frame) and of B (in A's frame).
Eigen::Matrix3d ComposedCovariance(const Se2& A, const Eigen::Matrix3d& covariance_A,
                                   const Eigen::Matrix3d& covariance_B, const Se2& B) {
  // A turn of A swings B's translation about A's end.
  const Eigen::Vector2d lever = A.rotation() * B.translation();
  Eigen::Matrix3d J_A = Eigen::Matrix3d::Identity();
  J_A(0, 2) = -lever.y();
  J_A(1, 2) = lever.x();
  Eigen::Matrix3d J_B = Eigen::Matrix3d::Identity();
  J_B.topLeftCorner<2, 2>() = A.rotation();
  return J_A * covariance_A * J_A.transpose() + J_B * covariance_B * J_B.transpose();
}

// Of A^-1, from that of A.
Eigen::Matrix3d InverseCovariance(const Se2& A, const Eigen::Matrix3d& covariance_A) {
  const Eigen::Matrix2d Rt = A.rotation().transpose();
  const Eigen::Vector2d back = Rt * A.translation();
  Eigen::Matrix3d J = Eigen::Matrix3d::Zero();
  J.topLeftCorner<2, 2>() = -Rt;
  J(0, 2) = -back.y();
  J(1, 2) = back.x();
  J(2, 2) = -1.0;
  return J * covariance_A * J.transpose();
}

// Two measurements of one relative pose as one: the information-weighted mean
// (exact here, the residual is linear in the measurement) and the summed information.
void FuseInto(PoseGraphEdge* fused, const PoseGraphEdge& other) {
  const Se2& a = fused->T_from_to;
  const Se2& b = other.T_from_to;
  const Eigen::Vector3d v_a(a.x_m, a.y_m, a.yaw_rad);
  const Eigen::Vector3d v_b(b.x_m, b.y_m, a.yaw_rad + NormalizeAngle(b.yaw_rad - a.yaw_rad));
  const Eigen::Matrix3d information = fused->information + other.information;
  const Eigen::Vector3d v = information.ldlt().solve(fused->information * v_a + other.information * v_b);
  fused->T_from_to = {v.x(), v.y(), NormalizeAngle(v.z())};
  fused->information = information;
}

}  // namespace

void PoseGraph2d::MergeNode(int node, int into, const Eigen::Matrix3d& offset_covariance) {
  if (node <= 0 || node >= size() || into < 0 || into >= size() || into == node) {
    throw std::invalid_argument("cannot merge pose graph node " + std::to_string(node) + " into " +
                                std::to_string(into) + " of " + std::to_string(size()) +
                                " (node 0 and merging a node into itself are not allowed)");
  }
  const Se2 T_into_node = pose(into).inverse() * pose(node);
  const Se2 T_node_into = T_into_node.inverse();
  const Eigen::Matrix3d covariance_node_into = InverseCovariance(T_into_node, offset_covariance);
  std::vector<PoseGraphEdge> edges;
  std::vector<PoseGraphEdge> moved;
  for (const PoseGraphEdge& e : edges_) {
    if (e.from != node && e.to != node) {
      edges.push_back(e);
      continue;
    }
    PoseGraphEdge m = e;
    m.tag = -1;
    const Eigen::Matrix3d covariance = e.information.inverse();
    if (e.to == node) {
      m.to = into;
      m.T_from_to = e.T_from_to * T_node_into;
      m.information = ComposedCovariance(e.T_from_to, covariance, covariance_node_into, T_node_into).inverse();
    } else {
      m.from = into;
      m.T_from_to = T_into_node * e.T_from_to;
      m.information = ComposedCovariance(T_into_node, offset_covariance, covariance, e.T_from_to).inverse();
    }
    if (m.from == m.to) continue;
    moved.push_back(m);
  }
  for (const PoseGraphEdge& m : moved) {
    const auto parallel = std::find_if(edges.begin(), edges.end(), [&m](const PoseGraphEdge& e) {
      return e.tag < 0 && e.from == m.from && e.to == m.to && e.huber_scale == m.huber_scale;
    });
    if (parallel == edges.end()) {
      edges.push_back(m);
    } else {
      FuseInto(&*parallel, m);
    }
  }
  EraseNode(node, std::move(edges));
}

bool PoseGraph2d::RemoveChainNode(int node) {
  if (node <= 0 || node >= size()) return false;
  int in = -1;
  int out = -1;
  int touching = 0;
  for (size_t e = 0; e < edges_.size(); ++e) {
    if (edges_[e].from != node && edges_[e].to != node) continue;
    ++touching;
    if (edges_[e].huber_scale > 0.0) return false;
    if (edges_[e].to == node) in = static_cast<int>(e);
    if (edges_[e].from == node) out = static_cast<int>(e);
  }
  if (touching != 2 || in < 0 || out < 0) return false;
  const PoseGraphEdge& a_node = edges_[static_cast<size_t>(in)];
  const PoseGraphEdge& node_b = edges_[static_cast<size_t>(out)];
  PoseGraphEdge joined;
  joined.from = a_node.from;
  joined.to = node_b.to;
  joined.T_from_to = a_node.T_from_to * node_b.T_from_to;
  joined.information = ComposedCovariance(a_node.T_from_to, a_node.information.inverse(),
                                          node_b.information.inverse(), node_b.T_from_to)
                           .inverse();
  std::vector<PoseGraphEdge> edges;
  for (const PoseGraphEdge& e : edges_) {
    if (e.from != node && e.to != node) edges.push_back(e);
  }
  if (joined.from != joined.to) edges.push_back(joined);
  EraseNode(node, std::move(edges));
  return true;
}

void PoseGraph2d::EraseNode(int node, std::vector<PoseGraphEdge> edges) {
  for (PoseGraphEdge& e : edges) {
    if (e.from > node) --e.from;
    if (e.to > node) --e.to;
  }
  edges_ = std::move(edges);
  poses_.erase(poses_.begin() + node);
}

int PoseGraph2d::AddNode(const Se2& T_world_node) {
  poses_.push_back(T_world_node);
  return size() - 1;
}

void PoseGraph2d::AddEdge(const PoseGraphEdge& edge) {
  if (edge.from < 0 || edge.to < 0 || edge.from >= size() || edge.to >= size() || edge.from == edge.to) {
    throw std::invalid_argument("pose graph edge " + std::to_string(edge.from) + " -> " + std::to_string(edge.to) +
                                " does not join two nodes of " + std::to_string(size()));
  }
  edges_.push_back(edge);
}

bool PoseGraph2d::Optimise(int max_iterations) {
  if (size() < 2 || edges_.empty()) return true;
  std::vector<std::array<double, 3>> blocks(poses_.size());
  for (size_t i = 0; i < poses_.size(); ++i) blocks[i] = {poses_[i].x_m, poses_[i].y_m, poses_[i].yaw_rad};
  ceres::Problem problem;
  for (const PoseGraphEdge& e : edges_) {
    // S = L^T of information = L L^T, so that S^T S = information.
    const Eigen::Matrix3d sqrt_information = e.information.llt().matrixL().transpose();
    ceres::CostFunction* cost =
        new ceres::AutoDiffCostFunction<Se2ErrorTerm, 3, 3, 3>(new Se2ErrorTerm(e.T_from_to, sqrt_information));
    ceres::LossFunction* loss = e.huber_scale > 0.0 ? new ceres::HuberLoss(e.huber_scale) : nullptr;
    problem.AddResidualBlock(cost, loss, blocks[static_cast<size_t>(e.from)].data(),
                             blocks[static_cast<size_t>(e.to)].data());
  }
  if (!problem.HasParameterBlock(blocks[0].data())) return true;
  problem.SetParameterBlockConstant(blocks[0].data());

  ceres::Solver::Options options;
  // Eigen's sparse Cholesky: Debian's CHOLMOD is built with OpenMP, whose
  // spinning worker threads cost more than these small graphs take to solve.
  options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  options.sparse_linear_algebra_library_type = ceres::EIGEN_SPARSE;
  std::string error;
  if (!options.IsValid(&error)) options.linear_solver_type = ceres::DENSE_QR;
  options.max_num_iterations = max_iterations;
  options.num_threads = 1;
  options.logging_type = ceres::SILENT;
  options.minimizer_progress_to_stdout = false;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  if (!summary.IsSolutionUsable()) return false;
  for (size_t i = 0; i < poses_.size(); ++i) {
    poses_[i] = {blocks[i][0], blocks[i][1], NormalizeAngle(blocks[i][2])};
  }
  return true;
}

}  // namespace internal
}  // namespace wb
