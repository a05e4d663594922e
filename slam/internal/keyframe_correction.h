#pragma once

#include <Eigen/Geometry>
#include <functional>
#include <vector>

#include "slam/record_spool.h"
#include "slam/se2.h"

namespace wb {
namespace internal {

// Every frame's pose from keyframe poses: frame i between keyframes k and k+1
// gets the world-from-odometry correction C = T_world_k * T_odom_k^-1
// interpolated between C_k and C_k+1 by frame index, applied to its own
// odometry pose; frames after the last keyframe keep its correction.
// 'first_frame[k]' is the frame keyframe k was made at (ascending, first 0).
// The frames' poses are read from the spool and visited in order.
inline void CorrectFrames(const RecordSpool<PoseRecord>& T_odom_frame, const std::vector<int>& first_frame,
                          const std::vector<Se2>& correction,
                          const std::function<void(const Eigen::Isometry3d&)>& visit) {
  size_t i = 0;  // frame index
  size_t k = 0;  // keyframe at or before it
  T_odom_frame.ForEach([&](const PoseRecord& record) {
    while (k + 1 < first_frame.size() && static_cast<size_t>(first_frame[k + 1]) <= i) ++k;
    Se2 C = correction[k];
    if (k + 1 < first_frame.size()) {
      const double s = static_cast<double>(i - static_cast<size_t>(first_frame[k])) /
                       static_cast<double>(first_frame[k + 1] - first_frame[k]);
      C = Interpolate(correction[k], correction[k + 1], s);
    }
    visit(LiftToIsometry3d(C) * FromPoseRecord(record));
    ++i;
  });
}

}  // namespace internal
}  // namespace wb
