#pragma once

// The metrics of one replay, scored against its ground truth with the
// metrics module (thesis eq. 1 per loop, centralized, evo APE/RPE), read in
// passes from the frame spool (frame_poses.h).

#include <cstdint>
#include <vector>

#include "common/record_spool.h"
#include "replay/frame_poses.h"
#include "replay/run_result.h"
#include "robot_model/tracks.h"
#include "slam/estimator.h"

namespace wb {

// An accepted loop closure is false when its relative pose disagrees with the
// ground truth's by more than this (SLAM issue: 0.2 m or 5 deg).
constexpr double kFalseLoopTranslation_m = 0.2;
constexpr double kFalseLoopRotation_deg = 5.0;
// The stricter count beside it: a closure more than 5 cm or 1 deg off (the
// statistics issue), about the core's own acceptance gates (2 cm tips, 1 deg).
constexpr double kStrictLoopTranslation_m = 0.05;
constexpr double kStrictLoopRotation_deg = 1.0;

// Each accepted closure against the ground truth at its two stamps. Throws
// std::logic_error for a closure that names a frame the spool does not hold.
LoopClosureScores ScoreLoopClosures(const std::vector<LoopClosure>& accepted, int rejected,
                                    const FrameSpool& frames);

// Loop ends: the start of the next loop; the last loop ends with the data
// (which may stop early, simulate --duration).
std::vector<double> LoopEnds(const Track& track, double last_stamp_s);

// Thesis eq. 1 of odometry and of the estimate per loop (ComputeThesisErrorsPerLoop),
// and the estimate's improvement over odometry.
std::vector<LoopScore> ScoreLoops(const FrameSpool& frames, const std::vector<double>& loop_ends_s);

// evo APE (no alignment, and the estimate SE(2)-aligned) and RPE of
// odometry and of the estimate.
ApeScores ScoreApe(const FrameSpool& frames);
RpeScores ScoreRpe(const FrameSpool& frames);

// Statistics of the tip errors; zeros when there is none.
ErrorStatistics TipErrorStatistics(const RecordSpool<double>& tip_errors_m);

}  // namespace wb
