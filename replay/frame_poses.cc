#include "replay/frame_poses.h"

namespace wb {

double StampSeconds(int64_t stamp_ns) { return static_cast<double>(stamp_ns) * 1e-9; }

StampedPose PoseOf(const FramePoses& f, PoseSource source) {
  const PoseRecord& r = source == PoseSource::kGroundTruth ? f.ground_truth
                        : source == PoseSource::kOdometry  ? f.odometry
                                                           : f.estimate;
  return {StampSeconds(f.stamp_ns), FromPoseRecord(r)};
}

void SpooledPairs::ForEach(const Visitor& visit) const {
  frames_.ForEach(
      [&](const FramePoses& f) { visit(PoseOf(f, PoseSource::kGroundTruth), PoseOf(f, source_)); });
}

PoseStream SpooledPath(const FrameSpool& frames, PoseSource source) {
  return [&frames, source](const std::function<void(const StampedPose&)>& visit) {
    frames.ForEach([&](const FramePoses& f) { visit(PoseOf(f, source)); });
  };
}

}  // namespace wb
