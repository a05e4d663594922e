#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "slam/se2.h"

namespace wb {
namespace internal {

// Every frame's pose from keyframe poses: frame i between keyframes k and k+1
// gets the world-from-odometry correction C = T_world_k * T_odom_k^-1
// interpolated between C_k and C_k+1 by frame index, applied to its own
// odometry pose; frames after the last keyframe keep its correction.
// 'first_frame[k]' is the frame keyframe k was made at (ascending, first 0).
inline std::vector<Eigen::Isometry3d> CorrectFrames(const std::vector<Eigen::Isometry3d>& T_odom_frame,
                                                    const std::vector<int>& first_frame,
                                                    const std::vector<Se2>& correction) {
  std::vector<Eigen::Isometry3d> out;
  out.reserve(T_odom_frame.size());
  size_t k = 0;
  for (size_t i = 0; i < T_odom_frame.size(); ++i) {
    while (k + 1 < first_frame.size() && static_cast<size_t>(first_frame[k + 1]) <= i) ++k;
    Se2 C = correction[k];
    if (k + 1 < first_frame.size()) {
      const double s = static_cast<double>(i - static_cast<size_t>(first_frame[k])) /
                       static_cast<double>(first_frame[k + 1] - first_frame[k]);
      C = Interpolate(correction[k], correction[k + 1], s);
    }
    out.push_back(LiftToIsometry3d(C) * T_odom_frame[i]);
  }
  return out;
}

}  // namespace internal
}  // namespace wb
