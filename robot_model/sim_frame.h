#pragma once

// One sensor frame of a simulated run: everything a dataset records at one
// time stamp. Plain data with no Bullet types, so that replay/ and slam/ can
// use it without depending on the simulator.

#include <Eigen/Geometry>
#include <array>
#include <cstdint>

#include "whisker_model/whisker_layout.h"

namespace wb {

// Screw order everywhere: FR, RR, RL, FL (the order of [rm3-ros: rm3_forward_kinematics.py]).
inline constexpr int kNumScrews = 4;
inline constexpr std::array<const char*, kNumScrews> kScrewNames = {"FR", "RR", "RL", "FL"};

struct SimFrame {
  int64_t stamp_ns = 0;  // simulated time since the start of the run

  // Ground truth from the physics engine (robot frame = base_link: origin on
  // the ground below the chassis centre, x forward, z up).
  Eigen::Isometry3d T_world_robot = Eigen::Isometry3d::Identity();
  Eigen::Vector3d v_robot_mps = Eigen::Vector3d::Zero();     // linear velocity in the robot frame
  Eigen::Vector3d w_robot_radps = Eigen::Vector3d::Zero();   // angular velocity in the robot frame

  // Odometry as the robot computes it (measured screw speeds through the
  // nominal forward kinematics, heading from the gyro).
  Eigen::Isometry3d T_odom_robot = Eigen::Isometry3d::Identity();
  Eigen::Vector3d odom_v_robot_mps = Eigen::Vector3d::Zero();
  Eigen::Vector3d odom_w_robot_radps = Eigen::Vector3d::Zero();

  // IMU (robot frame): gyro and specific force, noisy and biased.
  Eigen::Vector3d gyro_radps = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_mps2 = Eigen::Vector3d::Zero();

  // Screws: commanded and measured angular velocity, integrated measured angle.
  std::array<double, kNumScrews> screw_cmd_radps{};
  std::array<double, kNumScrews> screw_meas_radps{};
  std::array<double, kNumScrews> screw_angle_rad{};

  // Whiskers, index = WhiskerIndex(array, column). Raw TLV493D readings in LSB
  // of the sensor (lsb_mT per step), in each sensor's own frame.
  std::array<std::array<int16_t, 3>, kNumWhiskers> hall_lsb{};
  // Simulation truth, for testing the inverse model: tip in the robot frame,
  // mast deflection about the whisker frame's x and y axes, contact flag.
  std::array<Eigen::Vector3d, kNumWhiskers> tip_robot_m{};
  std::array<Eigen::Vector2d, kNumWhiskers> deflection_rad{};
  std::array<bool, kNumWhiskers> in_contact{};
};

}  // namespace wb
