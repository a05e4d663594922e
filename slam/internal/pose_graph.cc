#include "slam/internal/pose_graph.h"

#include <ceres/ceres.h>

#include <Eigen/Cholesky>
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

}  // namespace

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
