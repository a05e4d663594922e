#include <stdexcept>

#include "slam/estimator.h"
#include "slam/internal/voxel_map.h"

namespace wb {

namespace {

class OdometryEstimator : public Estimator {
 public:
  explicit OdometryEstimator(double voxel_size_m) : map_(voxel_size_m) {}
  std::string name() const override { return "odometry"; }
  Eigen::Isometry3d Process(const EstimatorFrame& frame) override {
    for (const TipObservation& tip : frame.contacts) map_.Insert(frame.T_odom_robot * tip.tip_robot_m);
    return frame.T_odom_robot;
  }
  std::vector<Eigen::Vector3d> Map() const override { return map_.Points(); }

 private:
  internal::VoxelMap map_;
};

}  // namespace

std::unique_ptr<Estimator> MakeOdometryEstimator(double voxel_size_m) {
  if (!(voxel_size_m > 0.0)) throw std::invalid_argument("voxel size must be positive");
  return std::make_unique<OdometryEstimator>(voxel_size_m);
}

}  // namespace wb
