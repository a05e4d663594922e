#include "simulator/rm3_robot.h"

#include <gtest/gtest.h>

#include <cmath>

#include "physics/arena.h"

namespace wb {
namespace {

// Runs the robot on flat empty floor with constant motor speeds; returns the
// base_link velocity in its own frame, averaged over the last two seconds.
Twist2 DriveWithMotorSpeeds(const std::array<double, 4>& motor_radps) {
  World world;
  ArenaLayout empty;
  BuildArena(world, empty, 1);
  Rm3Robot robot(world, Rm3Options{}, Eigen::Isometry3d::Identity());
  robot.SetScrewCommand(motor_radps);
  Twist2 mean;
  const int ticks = 6000, averaged = 2000;
  for (int k = 0; k < ticks; ++k) {
    robot.UpdateMotors(world.options().dt_s);
    world.Step();
    if (k >= ticks - averaged) {
      mean.vx_mps += robot.v_robot_mps().x() / averaged;
      mean.vy_mps += robot.v_robot_mps().y() / averaged;
      mean.wz_radps += robot.w_robot_radps().z() / averaged;
    }
  }
  return mean;
}

TEST(Rm3Physics, CounterRotatingScrewsDriveTheRobotForwardAsTheKinematicsPredict) {
  const double w = 4.0;  // rad/s
  const Twist2 v = DriveWithMotorSpeeds({-w, -w, w, w});
  const ScrewKinematics k;
  const double expected = k.radius_m * w * std::tan(k.helix_angle_rad);  // 0.18 m/s
  EXPECT_GT(v.vx_mps, 0.9 * expected);  // slip only slows it down
  EXPECT_LT(v.vx_mps, expected * 1.001);
  EXPECT_LT(std::abs(v.vy_mps), 0.05 * expected);
}

TEST(Rm3Physics, ReversedScrewsDriveItBackward) {
  const Twist2 v = DriveWithMotorSpeeds({4, 4, -4, -4});
  EXPECT_LT(v.vx_mps, -0.15);
}

TEST(Rm3Physics, CoRotatingScrewsRollItSidewaysAsTheKinematicsPredict) {
  // Rolling mode: the drums roll like wheels, v_y = r omega [rm3-ros: rm3_forward_kinematics.py].
  const double w = 2.0;
  const Twist2 v = DriveWithMotorSpeeds({-w, w, w, -w});
  const double expected = 0.078 * w;
  EXPECT_GT(v.vy_mps, 0.9 * expected);
  EXPECT_LT(v.vy_mps, expected * 1.001);
  EXPECT_LT(std::abs(v.vx_mps), 0.05 * expected);
}

TEST(Rm3Physics, EqualScrewSpeedsTurnItOnTheSpot) {
  const Twist2 v = DriveWithMotorSpeeds({-3, -3, -3, -3});
  const Twist2 expected = ForwardKinematics(ScrewKinematics{}, {-3, -3, -3, -3});
  EXPECT_GT(v.wz_radps, 0.85 * expected.wz_radps);
  EXPECT_LT(std::hypot(v.vx_mps, v.vy_mps), 0.01);
}

TEST(Rm3Physics, ScrewModeSlipsMoreThanRollingMode) {
  // The thread sliding along itself resists screw mode only (RM3 identified
  // dynamics: 33 % forward against 4 % lateral slip, [rm3-ros: rm3_dynamics.py]).
  const Twist2 forward = DriveWithMotorSpeeds({-4, -4, 4, 4});
  const Twist2 sideways = DriveWithMotorSpeeds({-4, 4, 4, -4});
  const ScrewKinematics k;
  const double forward_slip = 1.0 - forward.vx_mps / (k.radius_m * 4 * std::tan(k.helix_angle_rad));
  const double lateral_slip = 1.0 - sideways.vy_mps / (k.radius_m * 4);
  EXPECT_GT(forward_slip, lateral_slip);
}

}  // namespace
}  // namespace wb
