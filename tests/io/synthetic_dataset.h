#pragma once

// Deterministic fake SimFrames and DatasetInfo for the replay tests and the
// fixture program: every field gets a distinct, index-derived value so that
// a field written to the wrong place shows up in a decode check.

#include <Eigen/Geometry>
#include <string>

#include "io/dataset_writer.h"
#include "robot_model/sim_frame.h"

namespace wb::testing {

inline constexpr int64_t kSyntheticFramePeriodNs = 10'000'000;  // 100 Hz

inline DatasetInfo MakeSyntheticDatasetInfo() {
  DatasetInfo info;
  info.seed = 42;
  info.track = "synthetic_oval";
  info.loops = 2;
  info.sensor_rate_hz = 100;
  info.hall_lsb_mT = 0.098f;
  info.library = "whiskerbench-test 0.0.0";
  info.metadata = {{"physics.time_step_s", "0.001"}, {"git_revision", "test"}};
  for (int i = 0; i < kNumWhiskers; ++i) {
    WhiskerMount& m = info.mounts[i];
    m.T_robot_whisker = Eigen::Isometry3d::Identity();
    m.T_robot_whisker.translate(
        Eigen::Vector3d(-0.3 + 0.075 * ColumnOf(i), 0.2 - 0.08 * ArrayOf(i), 0.19));
    m.T_robot_whisker.rotate(Eigen::AngleAxisd(EIGEN_PI + 0.01 * i, Eigen::Vector3d::UnitX()));
    m.mast_length_m = 0.15;
  }
  return info;
}

inline SimFrame MakeSyntheticFrame(int k) {
  SimFrame f;
  const double t = 0.01 * k;
  f.stamp_ns = k * kSyntheticFramePeriodNs;
  f.T_world_robot = Eigen::Translation3d(1.0 + 0.1 * t, 2.0, 0.0) *
                    Eigen::AngleAxisd(0.05 * t, Eigen::Vector3d::UnitZ());
  f.v_robot_mps = {0.1, 0.001 * k, 0.0};
  f.w_robot_radps = {0.0, 0.0, 0.05};
  f.T_odom_robot = Eigen::Translation3d(0.1 * t, 0.001 * k, 0.0) *
                   Eigen::AngleAxisd(0.049 * t, Eigen::Vector3d::UnitZ());
  f.odom_v_robot_mps = {0.099, 0.0, 0.0};
  f.odom_w_robot_radps = {0.0, 0.0, 0.049};
  f.gyro_radps = {0.001, -0.002, 0.05 + 1e-4 * k};
  f.accel_mps2 = {0.01, 0.02, 9.81};
  for (int s = 0; s < kNumScrews; ++s) {
    f.screw_cmd_radps[s] = 10.0 + s;
    f.screw_meas_radps[s] = 9.9 + s;
    f.screw_angle_rad[s] = (9.9 + s) * t;
  }
  for (int i = 0; i < kNumWhiskers; ++i) {
    f.hall_lsb[i] = {static_cast<int16_t>(i - 32), static_cast<int16_t>(-k),
                     static_cast<int16_t>(1000 + i)};
    f.tip_robot_m[i] = {0.01 * i, -0.01 * i, 0.04};
    f.deflection_rad[i] = {0.001 * i, -0.001 * k};
    f.in_contact[i] = (i + k) % 7 == 0;
  }
  return f;
}

}  // namespace wb::testing
