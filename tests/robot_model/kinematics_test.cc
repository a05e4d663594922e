#include "robot_model/kinematics.h"

#include <gtest/gtest.h>

namespace wb {
namespace {

TEST(ScrewKinematics, ForwardInvertsInverse) {
  const ScrewKinematics k;
  for (const Twist2 t : {Twist2{0.2, 0, 0}, Twist2{0, -0.15, 0}, Twist2{0.05, 0.1, 0.3}}) {
    const Twist2 back = ForwardKinematics(k, InverseKinematics(k, t));
    EXPECT_NEAR(back.vx_mps, t.vx_mps, 1e-12);
    EXPECT_NEAR(back.vy_mps, t.vy_mps, 1e-12);
    EXPECT_NEAR(back.wz_radps, t.wz_radps, 1e-12);
  }
}

TEST(ScrewKinematics, ForwardMotionCounterRotatesTheSidesAtTheScrewModeSpeed) {
  const ScrewKinematics k;
  const auto w = InverseKinematics(k, {0.2, 0, 0});
  // |v| = r omega tan(alpha) in screw mode [rm3-ros: rm3_forward_kinematics.py].
  EXPECT_NEAR(std::abs(w[0]) * k.radius_m * std::tan(k.helix_angle_rad), 0.2, 1e-12);
  EXPECT_DOUBLE_EQ(w[0], w[1]);   // FR = RR
  EXPECT_DOUBLE_EQ(w[2], w[3]);   // RL = FL
  EXPECT_DOUBLE_EQ(w[0], -w[3]);  // right side against left side
}

}  // namespace
}  // namespace wb
