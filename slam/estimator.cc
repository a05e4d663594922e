#include "slam/estimator.h"

#include <cmath>
#include <map>
#include <stdexcept>
#include <tuple>

namespace wb {

namespace {

// First point per voxel, in insertion order per key: a std::map keeps the
// output order independent of hashing, so maps are byte-identical per run.
class VoxelMap {
 public:
  explicit VoxelMap(double voxel_size_m) : voxel_size_m_(voxel_size_m) {}
  void Insert(const Eigen::Vector3d& p_world_m) {
    const auto key = std::make_tuple(static_cast<long>(std::floor(p_world_m.x() / voxel_size_m_)),
                                     static_cast<long>(std::floor(p_world_m.y() / voxel_size_m_)),
                                     static_cast<long>(std::floor(p_world_m.z() / voxel_size_m_)));
    voxels_.emplace(key, p_world_m);
  }
  std::vector<Eigen::Vector3d> Points() const {
    std::vector<Eigen::Vector3d> points;
    points.reserve(voxels_.size());
    for (const auto& [key, point] : voxels_) points.push_back(point);
    return points;
  }

 private:
  double voxel_size_m_;
  std::map<std::tuple<long, long, long>, Eigen::Vector3d> voxels_;
};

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
  VoxelMap map_;
};

}  // namespace

std::unique_ptr<Estimator> MakeOdometryEstimator(double voxel_size_m) {
  if (!(voxel_size_m > 0.0)) throw std::invalid_argument("voxel size must be positive");
  return std::make_unique<OdometryEstimator>(voxel_size_m);
}

std::unique_ptr<Estimator> MakeEstimator(const std::string& name, double voxel_size_m,
                                         const nlohmann::json& overrides) {
  if (!overrides.is_object()) throw std::invalid_argument("estimator parameters must be a JSON object");
  if (name == "odometry") {
    if (!overrides.empty()) {
      throw std::invalid_argument("estimator 'odometry' has no parameters; got '" + overrides.dump() + "'");
    }
    return MakeOdometryEstimator(voxel_size_m);
  }
  if (name == "thesis" || name == "core") {
    throw std::invalid_argument("estimator '" + name + "' is not built yet (SLAM issue); available: odometry");
  }
  throw std::invalid_argument("unknown estimator '" + name + "': expected odometry, thesis or core");
}

}  // namespace wb
