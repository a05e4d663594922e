#include "slam/core/pose_graph_options.h"

#include <algorithm>
#include <cmath>

#include "common/option_rules.h"

namespace wb {

bool PoseGraphOptions::IsValid(std::string* why) const {
  return RequireNotNegative(odom_sigma_along_per_m, "odom_sigma_along_per_m", why) &&
         RequireNotNegative(odom_sigma_lateral_per_m, "odom_sigma_lateral_per_m", why) &&
         RequireNotNegative(odom_sigma_yaw_per_rad, "odom_sigma_yaw_per_rad", why) &&
         RequireNotNegative(odom_sigma_yaw_per_s, "odom_sigma_yaw_per_s", why) &&
         RequireNotNegative(odom_bias_walk_radps_per_sqrt_s, "odom_bias_walk_radps_per_sqrt_s", why) &&
         RequirePositive(odom_sigma_floor_m, "odom_sigma_floor_m", why) &&
         RequirePositive(odom_sigma_floor_rad, "odom_sigma_floor_rad", why) &&
         RequirePositive(loop_sigma_m, "loop_sigma_m", why) && RequirePositive(loop_sigma_rad, "loop_sigma_rad", why) &&
         RequireNotNegative(loop_huber_scale, "loop_huber_scale", why) &&
         RequireAtLeast(optimiser_iterations, 0, "optimiser_iterations", why);
}

namespace core {

Eigen::Matrix3d OdometryInformation(const PoseGraphOptions& options, const Se2& T_ab, double travel_m, double dt_s,
                                    double run_s) {
  const double along_m = std::max(options.odom_sigma_floor_m, options.odom_sigma_along_per_m * travel_m);
  const double lateral_m = std::max(options.odom_sigma_floor_m, options.odom_sigma_lateral_per_m * travel_m);
  const double bias_radps =
      std::sqrt(options.odom_sigma_yaw_per_s * options.odom_sigma_yaw_per_s +
                options.odom_bias_walk_radps_per_sqrt_s * options.odom_bias_walk_radps_per_sqrt_s * run_s);
  const double yaw_rad = std::max(options.odom_sigma_floor_rad,
                                  options.odom_sigma_yaw_per_rad * std::abs(T_ab.yaw_rad) + bias_radps * dt_s);
  Eigen::Matrix3d information = Eigen::Matrix3d::Zero();
  information(0, 0) = 1.0 / (along_m * along_m);
  information(1, 1) = 1.0 / (lateral_m * lateral_m);
  information(2, 2) = 1.0 / (yaw_rad * yaw_rad);
  return information;
}

Eigen::Matrix3d LoopCovariance(const PoseGraphOptions& options) {
  const double sigma_m2 = options.loop_sigma_m * options.loop_sigma_m;
  return Eigen::Vector3d(sigma_m2, sigma_m2, options.loop_sigma_rad * options.loop_sigma_rad).asDiagonal();
}

}  // namespace core
}  // namespace wb
