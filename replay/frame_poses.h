#pragma once

// Every frame's poses of a replay -- ground truth, odometry and the estimate --
// kept on disk while it runs (record_spool.h): a 1 km run has 537 588 frames.
// Scoring and the run outputs read them back in passes.

#include <cstdint>

#include "common/record_spool.h"
#include "io/trajectory.h"
#include "replay/metrics.h"

namespace wb {

struct FramePoses {
  int64_t stamp_ns = 0;
  PoseRecord ground_truth, odometry, estimate;
};
using FrameSpool = RecordSpool<FramePoses>;

enum class PoseSource { kGroundTruth, kOdometry, kEstimate };

double StampSeconds(int64_t stamp_ns);

StampedPose PoseOf(const FramePoses& f, PoseSource source);

// Ground truth against odometry or the estimate, read from the spool in every pass.
class SpooledPairs : public PosePairs {
 public:
  SpooledPairs(const FrameSpool& frames, PoseSource source) : frames_(frames), source_(source) {}
  size_t size() const override { return frames_.size(); }
  void ForEach(const Visitor& visit) const override;

 private:
  const FrameSpool& frames_;
  PoseSource source_;
};

// One of the three paths as a PoseStream (WriteTum).
PoseStream SpooledPath(const FrameSpool& frames, PoseSource source);

}  // namespace wb
