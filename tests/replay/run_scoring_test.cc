// The metrics of a run, from a frame spool: loops split where the track's
// loops start, each accepted closure checked against the truth, evo APE/RPE.

#include "replay/run_scoring.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace wb {
namespace {

Eigen::Isometry3d At(double x_m, double y_m, double yaw_deg = 0.0) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(x_m, y_m, 0.0);
  T.linear() = Eigen::AngleAxisd(yaw_deg * M_PI / 180.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return T;
}

// Ten frames one second apart along x; odometry 0.1 m off in y, the
// estimate on the truth.
void FillStraightRun(FrameSpool& frames) {
  for (int k = 0; k < 10; ++k) {
    frames.Append({int64_t{k} * 1'000'000'000, ToPoseRecord(At(0.5 * k, 0.0)), ToPoseRecord(At(0.5 * k, 0.1)),
                   ToPoseRecord(At(0.5 * k, 0.0))});
  }
}

TEST(RunScoring, EndsEachLoopWhereTheNextStartsAndTheLastWithTheData) {
  TrackOptions options;
  options.name = "circle";
  options.loops = 3;
  const Track track = MakeTrack(options);
  const std::vector<double>& starts = track.loop_start_s();
  ASSERT_EQ(starts.size(), 3u);
  EXPECT_EQ(LoopEnds(track, starts[2] + 5.0), (std::vector<double>{starts[1], starts[2], starts[2] + 5.0}));
  // Data that stops inside the second loop: two loops, the second ends with the data.
  EXPECT_EQ(LoopEnds(track, starts[1] + 1.0), (std::vector<double>{starts[1], starts[1] + 1.0}));
  // A loop that starts exactly where the data ends adds no loop.
  EXPECT_EQ(LoopEnds(track, starts[1]), (std::vector<double>{starts[1]}));
}

TEST(RunScoring, ScoresEachLoopOfOdometryAndEstimateAndTheImprovement) {
  FrameSpool frames("run scoring test");
  FillStraightRun(frames);
  const std::vector<LoopScore> loops = ScoreLoops(frames, {4.0, 9.0});
  ASSERT_EQ(loops.size(), 2u);
  EXPECT_NEAR(loops[0].odometry.up_to_loop_end.rmse_m, 0.1, 1e-12);
  EXPECT_EQ(loops[0].odometry.up_to_loop_end.count, 5u);
  EXPECT_EQ(loops[1].odometry.loop_only.count, 5u);
  EXPECT_NEAR(loops[1].estimate.up_to_loop_end.rmse_m, 0.0, 1e-12);
  EXPECT_NEAR(loops[1].difference_pct, 100.0, 1e-9);
}

TEST(RunScoring, ScoresApeWithAndWithoutAlignmentAndRpe) {
  FrameSpool frames("run scoring test");
  FillStraightRun(frames);
  const ApeScores ape = ScoreApe(frames);
  EXPECT_NEAR(ape.odometry.rmse_m, 0.1, 1e-12);
  EXPECT_NEAR(ape.estimate.rmse_m, 0.0, 1e-12);
  EXPECT_EQ(ape.estimate_se2_aligned.count, 10u);
  const RpeScores rpe = ScoreRpe(frames);
  EXPECT_NEAR(rpe.odometry.rmse_m, 0.0, 1e-12);  // a constant offset moves nothing relative
  EXPECT_EQ(rpe.estimate.count, 9u);
}

TEST(RunScoring, AClosureIsFalseBeyondTwentyCentimetresOrFiveDegreesOfTheTruth) {
  FrameSpool frames("run scoring test");
  FillStraightRun(frames);
  const int64_t from = 0, to = 4'000'000'000;  // truth: 2 m along x
  const std::vector<LoopClosure> closures = {
      {from, to, At(2.0, 0.0)}, {from, to, At(2.3, 0.0)}, {from, to, At(2.0, 0.0, 6.0)}, {from, to, At(2.1, 0.0, 4.0)}};
  const LoopClosureScores scores = ScoreLoopClosures(closures, 7, frames);
  EXPECT_EQ(scores.accepted, 4);
  EXPECT_EQ(scores.rejected, 7);
  EXPECT_EQ(scores.false_accepted, 2);
  ASSERT_EQ(scores.each.size(), 4u);
  EXPECT_EQ(scores.each[0].from_s, 0.0);
  EXPECT_EQ(scores.each[0].to_s, 4.0);
  EXPECT_NEAR(scores.each[0].error_m, 0.0, 1e-12);
  EXPECT_FALSE(scores.each[0].is_false);
  EXPECT_NEAR(scores.each[1].error_m, 0.3, 1e-12);
  EXPECT_TRUE(scores.each[1].is_false);
  EXPECT_NEAR(scores.each[2].error_deg, 6.0, 1e-9);
  EXPECT_TRUE(scores.each[2].is_false);
  EXPECT_FALSE(scores.each[3].is_false);
  EXPECT_EQ(scores.false_beyond_translation_m, 0.2);
  EXPECT_EQ(scores.false_beyond_rotation_deg, 5.0);
}

TEST(RunScoring, CountsClosuresBeyondFiveCentimetresOrOneDegreeAndGivesTheirErrorDistribution) {
  FrameSpool frames("run scoring test");
  FillStraightRun(frames);
  const int64_t from = 0, to = 4'000'000'000;  // truth: 2 m along x
  // Off by 1, 3, 6 and 30 cm; the 3 cm one also by 1.5 deg.
  const std::vector<LoopClosure> closures = {
      {from, to, At(2.01, 0.0)}, {from, to, At(2.0, 0.03, 1.5)}, {from, to, At(2.06, 0.0)}, {from, to, At(2.3, 0.0)}};
  const LoopClosureScores scores = ScoreLoopClosures(closures, 0, frames);
  EXPECT_EQ(scores.false_accepted, 1);
  EXPECT_EQ(scores.beyond_strict, 3);  // 3 cm at 1.5 deg, 6 cm, 30 cm
  EXPECT_EQ(scores.strict_beyond_translation_m, 0.05);
  EXPECT_EQ(scores.strict_beyond_rotation_deg, 1.0);
  // numpy.percentile([1, 3, 6, 30], 50) = 4.5, (.., 95) = 6 + 0.85 * 24 = 26.4.
  EXPECT_NEAR(scores.errors.median_m, 0.045, 1e-9);
  EXPECT_NEAR(scores.errors.p95_m, 0.264, 1e-9);
  EXPECT_NEAR(scores.errors.max_m, 0.30, 1e-9);
  EXPECT_NEAR(scores.errors.max_deg, 1.5, 1e-9);
  EXPECT_NEAR(scores.errors.median_deg, 0.0, 1e-9);
}

TEST(RunScoring, WithoutClosuresTheErrorDistributionIsNotANumber) {
  FrameSpool frames("run scoring test");
  FillStraightRun(frames);
  const LoopClosureScores scores = ScoreLoopClosures({}, 3, frames);
  EXPECT_EQ(scores.beyond_strict, 0);
  EXPECT_TRUE(std::isnan(scores.errors.median_m));
  EXPECT_TRUE(std::isnan(scores.errors.max_deg));
}

TEST(RunScoring, AClosureAtAStampWithoutAFrameIsALogicError) {
  FrameSpool frames("run scoring test");
  FillStraightRun(frames);
  try {
    ScoreLoopClosures({{0, 5, At(0.0, 0.0)}}, 0, frames);
    FAIL() << "a closure to a frame that does not exist was scored";
  } catch (const std::logic_error& e) {
    EXPECT_STREQ(e.what(), "loop closure between stamps 0 and 5 ns names a frame the estimator never saw");
  }
}

TEST(RunScoring, TipStatisticsAreZeroWithoutTipsAndExactWithThem) {
  RecordSpool<double> tips("tip errors");
  EXPECT_EQ(TipErrorStatistics(tips).count, 0u);
  EXPECT_EQ(TipErrorStatistics(tips).rmse_m, 0.0);
  tips.Append(0.001);
  tips.Append(0.003);
  const ErrorStatistics stats = TipErrorStatistics(tips);
  EXPECT_EQ(stats.count, 2u);
  EXPECT_DOUBLE_EQ(stats.median_m, 0.002);
  EXPECT_DOUBLE_EQ(stats.max_m, 0.003);
}

}  // namespace
}  // namespace wb
