#pragma once

// Stage 5 of "core": the pose graph's noise model and solver. Odometry edges
// carry the odometry noise model (docs/odometry.md), loop edges the
// registration's precision with a robust loss.

#include <Eigen/Core>
#include <string>

#include "common/fields.h"
#include "slam/internal/se2.h"

namespace wb {

struct PoseGraphOptions {
  // Odometry sigmas from docs/odometry.md: forward slip ~6 %,
  // lateral below 1 %, gyro scale error 1.5 %, gyro bias left after averaging
  // 2 s of 3.39e-4 rad/s/sqrt(Hz) white noise at the start (2.4e-4 rad/s).
  double odom_sigma_along_per_m = 0.06;
  double odom_sigma_lateral_per_m = 0.01;
  double odom_sigma_yaw_per_rad = 0.015;
  double odom_sigma_yaw_per_s = 2.4e-4;
  // The bias then walks (docs/odometry.md: 3.88e-5 rad/s^2/sqrt(Hz), ADIS16448):
  // its sigma at run time t is sqrt(odom_sigma_yaw_per_s^2 + walk^2 t), 2e-3 rad/s after an hour.
  double odom_bias_walk_radps_per_sqrt_s = 3.88e-5;
  double odom_sigma_floor_m = 0.001;     // keeps a short edge's information finite
  double odom_sigma_floor_rad = 0.0005;  // likewise for its heading
  double loop_sigma_m = 0.02;    // about the inlier distance
  double loop_sigma_rad = 0.01;
  double loop_huber_scale = 2.0;  // whitened: residuals beyond 2 sigma count linearly
  int optimiser_iterations = 30;

  template <class V>
  void Visit(V& v) {
    v(WB_FIELD(odom_sigma_along_per_m, "odometry sigma along the heading per metre travelled"));
    v(WB_FIELD(odom_sigma_lateral_per_m, "odometry sigma across the heading per metre travelled"));
    v(WB_FIELD(odom_sigma_yaw_per_rad, "odometry heading sigma per radian turned"));
    v(WB_FIELD(odom_sigma_yaw_per_s, "gyro bias sigma at the start [rad/s]"));
    v(WB_FIELD(odom_bias_walk_radps_per_sqrt_s, "gyro bias random walk"));
    v(WB_FIELD(odom_sigma_floor_m, "least translation sigma of an odometry edge"));
    v(WB_FIELD(odom_sigma_floor_rad, "least heading sigma of an odometry edge"));
    v(WB_FIELD(loop_sigma_m, "translation sigma of a loop edge"));
    v(WB_FIELD(loop_sigma_rad, "heading sigma of a loop edge"));
    v(WB_FIELD(loop_huber_scale, "Huber loss of a loop edge, in sigmas; 0: none"));
    v(WB_FIELD(optimiser_iterations, "Levenberg-Marquardt iterations per solve"));
  }
  bool IsValid(std::string* why) const;
};

namespace core {

// Diagonal information in the earlier node's frame of the odometry motion
// T_ab over travel_m and dt_s, at run time run_s (the node's): along and
// across the robot's heading, and yaw (gyro scale error on the turn, the bias,
// which walks from its start value, over time).
Eigen::Matrix3d OdometryInformation(const PoseGraphOptions& options, const Se2& T_ab, double travel_m, double dt_s,
                                    double run_s);

Eigen::Matrix3d LoopCovariance(const PoseGraphOptions& options);

}  // namespace core
}  // namespace wb
