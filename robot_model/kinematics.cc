#include "robot_model/kinematics.h"

#include <cmath>

namespace wb {

std::array<double, 4> InverseKinematics(const ScrewKinematics& k, const Twist2& twist) {
  const double cot = 1.0 / std::tan(k.helix_angle_rad);
  std::array<double, 4> screw_radps{};
  for (size_t i = 0; i < 4; ++i) {
    screw_radps[i] = (kScrewSignX[i] * cot * twist.vx_mps + kScrewSignY[i] * twist.vy_mps -
                      (k.lx_m + k.ly_m * cot) * twist.wz_radps) /
                     k.radius_m;
  }
  return screw_radps;
}

Twist2 ForwardKinematics(const ScrewKinematics& k, const std::array<double, 4>& w) {
  const double tan_a = std::tan(k.helix_angle_rad);
  const double cot = 1.0 / tan_a;
  Twist2 t;
  t.vx_mps = k.radius_m / 4.0 * tan_a * (-w[0] - w[1] + w[2] + w[3]);
  t.vy_mps = k.radius_m / 4.0 * (-w[0] + w[1] + w[2] - w[3]);
  t.wz_radps = -k.radius_m / 4.0 * (w[0] + w[1] + w[2] + w[3]) / (k.lx_m + k.ly_m * cot);
  return t;
}

}  // namespace wb
