#pragma once

// RM3 four-screw kinematics [rm3-ros: rm3_forward_kinematics.py, rm3_inverse_kinematics.py].
// Screw order FR, RR, RL, FL; screw
// speeds in rad/s as the motors report them (the signs include the mirrored
// mounting of the left motors).

#include <Eigen/Core>
#include <array>

namespace wb {

struct Twist2 {
  double vx_mps = 0.0;     // forward, robot frame
  double vy_mps = 0.0;     // left, robot frame
  double wz_radps = 0.0;   // yaw rate
};

struct ScrewKinematics {
  double radius_m = 0.078;            // r
  double helix_angle_rad = M_PI / 6;  // alpha = 30 deg
  double lx_m = 0.15;                 // half distance between front and rear screws
  double ly_m = 0.30;                 // half distance between left and right screws
};

// Signs of the inverse kinematics per screw [FR, RR, RL, FL].
inline constexpr std::array<double, 4> kScrewSignX = {-1, -1, +1, +1};
inline constexpr std::array<double, 4> kScrewSignY = {-1, +1, +1, -1};

std::array<double, 4> InverseKinematics(const ScrewKinematics& k, const Twist2& twist);
// Least-squares body twist from four screw speeds: inconsistent speeds mean slip.
Twist2 ForwardKinematics(const ScrewKinematics& k, const std::array<double, 4>& screw_radps);

}  // namespace wb
