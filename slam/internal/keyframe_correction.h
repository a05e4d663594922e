#pragma once

#include <Eigen/Geometry>
#include <functional>
#include <vector>

#include "common/record_spool.h"
#include "slam/internal/se2.h"

namespace wb {
namespace internal {

struct KeyframeCorrection {
  int first_frame = 0;  // the frame the keyframe was made at
  Se2 correction;       // world from odometry at the keyframe: T_world_k * T_odom_k^-1
};

// Every frame's pose from keyframe poses: frame i between keyframes k and k+1
// gets the correction interpolated between C_k and C_k+1 by frame index,
// applied to its own odometry pose; frames after the last keyframe keep its
// correction. 'next_keyframe' yields the keyframes in order (first frames
// ascending, the first 0) and returns false after the last; only two are held.
// The frames' poses are read from the spool and visited in order.
inline void CorrectFrames(const RecordSpool<PoseRecord>& T_odom_frame,
                          const std::function<bool(KeyframeCorrection*)>& next_keyframe,
                          const std::function<void(const Eigen::Isometry3d&)>& visit) {
  KeyframeCorrection current;
  KeyframeCorrection next;
  bool has_next = next_keyframe(&current) && next_keyframe(&next);
  size_t i = 0;  // frame index
  T_odom_frame.ForEach([&](const PoseRecord& record) {
    while (has_next && static_cast<size_t>(next.first_frame) <= i) {
      current = next;
      has_next = next_keyframe(&next);
    }
    Se2 C = current.correction;
    if (has_next) {
      const double s = static_cast<double>(i - static_cast<size_t>(current.first_frame)) /
                       static_cast<double>(next.first_frame - current.first_frame);
      C = Interpolate(current.correction, next.correction, s);
    }
    visit(LiftToIsometry3d(C) * FromPoseRecord(record));
    ++i;
  });
}

// The same for keyframes held in memory: 'first_frame[k]' and 'correction[k]' of keyframe k.
inline void CorrectFrames(const RecordSpool<PoseRecord>& T_odom_frame, const std::vector<int>& first_frame,
                          const std::vector<Se2>& correction,
                          const std::function<void(const Eigen::Isometry3d&)>& visit) {
  size_t k = 0;
  CorrectFrames(
      T_odom_frame,
      [&](KeyframeCorrection* keyframe) {
        if (k >= first_frame.size()) return false;
        *keyframe = {first_frame[k], correction[k]};
        ++k;
        return true;
      },
      visit);
}

}  // namespace internal
}  // namespace wb
