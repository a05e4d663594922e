#include "slam/estimator.h"

#include <stdexcept>

#include "common/fields.h"

#include "slam/core/core_estimator.h"
#include "slam/internal/voxel_map.h"
#include "slam/thesis/thesis_estimator.h"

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

std::unique_ptr<Estimator> MakeEstimator(const std::string& name, double voxel_size_m,
                                         const nlohmann::json& overrides) {
  if (!overrides.is_object()) throw std::invalid_argument("estimator parameters must be a JSON object");
  if (name == "odometry") {
    if (!overrides.empty()) {
      throw std::invalid_argument("estimator 'odometry' has no parameters; got '" + overrides.dump() + "'");
    }
    return MakeOdometryEstimator(voxel_size_m);
  }
  if (name == "core") {
    if (!(voxel_size_m > 0.0)) throw std::invalid_argument("voxel size must be positive");
    CoreOptions options;
    ApplyJsonFields(overrides, "estimator 'core'", &options);
    return MakeCoreEstimator(options, voxel_size_m);
  }
  if (name == "thesis") return MakeThesisEstimator(voxel_size_m, overrides);
  throw std::invalid_argument("unknown estimator '" + name + "': expected odometry, thesis or core");
}

}  // namespace wb
