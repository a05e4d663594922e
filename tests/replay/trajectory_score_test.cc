// Two trajectories from anywhere scored with the replay's metrics
// (replay/trajectory_score.h): the replay's own figures for the same poses,
// loops split by the ends given, the APE alone aligned, and clear refusals.

#include "replay/trajectory_score.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "replay/run_scoring.h"
#include "tests/common/broken_rule.h"

namespace wb {
namespace {

Eigen::Isometry3d At(double x_m, double y_m, double yaw_rad = 0.0) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(x_m, y_m, 0.0);
  T.linear() = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return T;
}

// Poses 0.1 s apart, from 0 s: the truth on a quarter circle, the estimate
// drifting outwards and turning a little more.
Trajectory Truth(int poses) {
  Trajectory t;
  for (int k = 0; k < poses; ++k) t.push_back({0.1 * k, At(std::sin(0.05 * k), 1.0 - std::cos(0.05 * k), 0.05 * k)});
  return t;
}
Trajectory Drifting(int poses) {
  Trajectory t;
  for (int k = 0; k < poses; ++k) {
    const double r_m = 1.0 + 0.002 * k;
    t.push_back({0.1 * k, At(r_m * std::sin(0.051 * k), 1.0 - r_m * std::cos(0.051 * k), 0.052 * k)});
  }
  return t;
}
Trajectory Shifted(Trajectory t, double dy_m) {
  for (StampedPose& p : t) p.T_world_robot.translation().y() += dy_m;
  return t;
}

std::string ScoreError(const Trajectory& reference, const Trajectory& estimate, const TrajectoryScoreOptions& o) {
  return InvalidArgumentOf([&] { ScoreTrajectories(reference, estimate, o); });
}

TEST(TrajectoryScore, GivesTheReplaysOwnFiguresForTheSamePoses) {
  FrameSpool frames("trajectory score test");
  for (size_t i = 0; i < 40; ++i) {
    const PoseRecord gt = ToPoseRecord(Truth(40)[i].T_world_robot), est = ToPoseRecord(Drifting(40)[i].T_world_robot);
    frames.Append({static_cast<int64_t>(i) * 100'000'000, gt, est, est});  // odometry = estimate
  }
  Trajectory truth, estimate;  // on the replay's stamps
  frames.ForEach([&](const FramePoses& f) {
    truth.push_back(PoseOf(f, PoseSource::kGroundTruth));
    estimate.push_back(PoseOf(f, PoseSource::kEstimate));
  });
  const std::vector<double> ends_s = {1.55, truth.back().stamp_s};
  const std::vector<LoopScore> replayed = ScoreLoops(frames, ends_s);
  TrajectoryScoreOptions options;
  options.loop_ends_s = ends_s;
  const TrajectoryScore score = ScoreTrajectories(truth, estimate, options);
  ASSERT_EQ(score.per_loop.size(), 2u);
  for (size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(score.per_loop[k].up_to_loop_end.rmse_m, replayed[k].estimate.up_to_loop_end.rmse_m);
    EXPECT_EQ(score.per_loop[k].up_to_loop_end.centralized_rmse_m,
              replayed[k].estimate.up_to_loop_end.centralized_rmse_m);
    EXPECT_EQ(score.per_loop[k].loop_only.rmse_m, replayed[k].estimate.loop_only.rmse_m);
    EXPECT_EQ(score.per_loop[k].loop_only.count, replayed[k].estimate.loop_only.count);
  }
  EXPECT_EQ(score.whole_run.rmse_m, replayed[1].estimate.up_to_loop_end.rmse_m);  // the last end is the last stamp
  const ApeScores ape = ScoreApe(frames);
  EXPECT_EQ(score.ape.stats.rmse_m, ape.estimate.rmse_m);
  EXPECT_EQ(score.ape.stats.median_m, ape.estimate.median_m);
  EXPECT_EQ(score.rpe.stats.rmse_m, ScoreRpe(frames).estimate.rmse_m);
  EXPECT_EQ(score.rpe.stats.max_m, ScoreRpe(frames).estimate.max_m);
  options.ape = ParseApeAlignment("se2");
  EXPECT_EQ(ScoreTrajectories(truth, estimate, options).ape.stats.rmse_m, ape.estimate_se2_aligned.rmse_m);
}

TEST(TrajectoryScore, SplitsTheRunAtTheLoopEndsAndAlwaysScoresTheWholeRun) {
  TrajectoryScoreOptions options;
  options.loop_ends_s = {0.2, 0.4};
  const TrajectoryScore score = ScoreTrajectories(Truth(5), Shifted(Truth(5), 0.01), options);
  ASSERT_EQ(score.per_loop.size(), 2u);
  EXPECT_EQ(score.per_loop[0].end_stamp_s, 0.2);
  EXPECT_EQ(score.per_loop[0].loop_only.count, 3u);  // 0, 0.1 and 0.2 s: a loop holds its end
  EXPECT_EQ(score.per_loop[1].loop_only.count, 2u);
  EXPECT_EQ(score.per_loop[1].up_to_loop_end.count, 5u);
  EXPECT_NEAR(score.per_loop[1].loop_only.rmse_m, 0.01, 1e-15);
  EXPECT_NEAR(score.whole_run.rmse_m, 0.01, 1e-15);
  EXPECT_NEAR(score.whole_run.centralized_rmse_m, 0.0, 1e-15);  // a shift is no error of shape
  EXPECT_TRUE(ScoreTrajectories(Truth(5), Truth(5)).per_loop.empty());
}

TEST(TrajectoryScore, ScoresOnlyThePosesAssociatedByStamp) {
  Trajectory every_other;
  const Trajectory truth = Truth(10);
  for (size_t i = 0; i < truth.size(); i += 2) every_other.push_back(truth[i]);
  const TrajectoryScore score = ScoreTrajectories(truth, every_other);
  EXPECT_EQ(score.reference_poses, 10u);
  EXPECT_EQ(score.estimate_poses, 5u);
  EXPECT_EQ(score.associated_poses, 5u);
  EXPECT_EQ(score.whole_run.count, 5u);
  TrajectoryScoreOptions late;
  late.association.estimate_time_offset_s = -10.0;  // the estimate's clock runs 10 s ahead
  Trajectory ahead = truth;
  for (StampedPose& p : ahead) p.stamp_s += 10.0;
  EXPECT_EQ(ScoreTrajectories(truth, ahead, late).associated_poses, 10u);
}

TEST(TrajectoryScore, AlignsTheEstimateForTheApeAloneNeverForEquationOne) {
  TrajectoryScoreOptions options;
  options.ape = ParseApeAlignment("se2");
  const TrajectoryScore score = ScoreTrajectories(Truth(20), Shifted(Truth(20), 0.5), options);
  EXPECT_NEAR(score.ape.stats.rmse_m, 0.0, 1e-12);
  EXPECT_NEAR(score.whole_run.rmse_m, 0.5, 1e-12);
}

TEST(TrajectoryScore, ALoopEndOutsideTheAssociatedGroundTruthIsRefused) {
  TrajectoryScoreOptions options;
  options.loop_ends_s = {0.2, 5.0};
  EXPECT_EQ(ScoreError(Truth(5), Truth(5), options),
            "ScoreTrajectories: loop_ends_s[1] = 5 s is outside the associated ground truth, [0, 0.4] s; expected "
            "every loop end within it");
  options.loop_ends_s = {-1.0, 0.4};
  EXPECT_EQ(ScoreError(Truth(5), Truth(5), options),
            "ScoreTrajectories: loop_ends_s[0] = -1 s is outside the associated ground truth, [0, 0.4] s; expected "
            "every loop end within it");
}

TEST(TrajectoryScore, AnEndOneUlpPastTheLastStampIsShownAsItIs) {
  TrajectoryScoreOptions options;
  options.loop_ends_s = {std::nextafter(0.4, 1.0)};
  EXPECT_EQ(ScoreError(Truth(5), Truth(5), options),
            "ScoreTrajectories: loop_ends_s[0] = 0.4000000000000001 s is outside the associated ground truth, [0, "
            "0.4] s; expected every loop end within it");
}

TEST(TrajectoryScore, TrajectoriesWithoutACommonStampAreRefusedByTheAssociation) {
  Trajectory later = Truth(5);
  for (StampedPose& p : later) p.stamp_s += 10.0;
  try {
    ScoreTrajectories(Truth(5), later);
    FAIL() << "trajectories on different time bases were scored";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(),
                 "AssociateByStamp: no matching stamps between reference [0.000000, 0.400000] s and estimate "
                 "[10.000000, 10.400000] s with max_time_difference_s 0.010000 and estimate_time_offset_s 0.000000; "
                 "expected overlapping time bases");
  }
}

TEST(TrajectoryScore, InvalidOptionsAreRefusedWithTheRuleBroken) {
  TrajectoryScoreOptions options;
  options.loop_ends_s = {0.3, 0.1};
  EXPECT_EQ(ScoreError(Truth(5), Truth(5), options),
            "ScoreTrajectories: loop_ends_s must increase strictly, got 0.1 after 0.3");
}

INSTANTIATE_TEST_SUITE_P(
    TrajectoryScoreOptions, RuleTest,
    testing::Values(Broken<TrajectoryScoreOptions>("LoopEndsMustBeFinite",
                                                   [](TrajectoryScoreOptions* o) { o->loop_ends_s = {1.0, NAN}; },
                                                   "loop_ends_s[1] must be finite, got nan"),
                    Broken<TrajectoryScoreOptions>("LoopEndsMustIncreaseStrictly",
                                                   [](TrajectoryScoreOptions* o) { o->loop_ends_s = {1.0, 1.0}; },
                                                   "loop_ends_s must increase strictly, got 1 after 1"),
                    Broken<TrajectoryScoreOptions>(
                        "AssociationMustBeValid",
                        [](TrajectoryScoreOptions* o) { o->association.max_time_difference_s = -1.0; },
                        "association: max_time_difference_s must be a finite number >= 0, got -1"),
                    Broken<TrajectoryScoreOptions>("ApeMustBeValid",
                                                   [](TrajectoryScoreOptions* o) { o->ape.correct_scale = true; },
                                                   "ape: correct_scale needs alignment kSe3 or kSe2 (evo's "
                                                   "scale-only mode is not offered), got alignment kNone"),
                    Broken<TrajectoryScoreOptions>("RpeMustBeValid",
                                                   [](TrajectoryScoreOptions* o) { o->rpe.delta_frames = 0; },
                                                   "rpe: delta_frames must be at least 1, got 0")),
    RuleName);

TEST(TrajectoryScore, AlignmentsAreNamedAsScoreAlignTakesThem) {
  for (const char* name : {"none", "se2", "se3", "sim3"}) EXPECT_EQ(ApeAlignmentName(ParseApeAlignment(name)), name);
  EXPECT_TRUE(ParseApeAlignment("sim3").correct_scale);
  EXPECT_EQ(ParseApeAlignment("se3").alignment, Alignment::kSe3);
  EXPECT_EQ(InvalidArgumentOf([] { ParseApeAlignment("umeyama"); }),
            "unknown alignment 'umeyama': expected none, se2, se3 or sim3");
}

TEST(TrajectoryScore, ItsJsonWritesTheErrorsAndStatisticsAsResultJsonDoes) {
  TrajectoryScoreOptions options;
  options.loop_ends_s = {0.2, 0.4};
  options.ape = ParseApeAlignment("se2");
  const TrajectoryScore score = ScoreTrajectories(Truth(5), Shifted(Truth(5), 0.01), options);
  const nlohmann::json j = ToJson(score);
  EXPECT_EQ(j["poses"], nlohmann::json({{"ground_truth", 5}, {"estimate", 5}, {"associated", 5}}));
  EXPECT_EQ(j["association"], nlohmann::json({{"max_time_difference_s", 0.01}, {"estimate_time_offset_s", 0.0}}));
  EXPECT_EQ(j["whole_run"], ToJson(score.whole_run));
  EXPECT_EQ(j["per_loop"][1], nlohmann::json({{"loop", 2},
                                              {"end_s", 0.4},
                                              {"up_to_loop_end", ToJson(score.per_loop[1].up_to_loop_end)},
                                              {"loop_only", ToJson(score.per_loop[1].loop_only)}}));
  nlohmann::json ape = ToJson(score.ape.stats);
  ape["alignment"] = j["ape"]["alignment"];
  EXPECT_EQ(j["ape"], ape);
  EXPECT_EQ(j["ape"]["alignment"]["name"], "se2");
  EXPECT_NEAR(j["ape"]["alignment"]["scale"].get<double>(), 1.0, 1e-12);  // SE(2): no scale
  EXPECT_NEAR(j["ape"]["alignment"]["T_reference_estimate"]["translation_m"][1].get<double>(), -0.01, 1e-12);
  nlohmann::json rpe = ToJson(score.rpe.stats);
  rpe["delta_frames"] = 1;
  rpe["all_pairs"] = false;
  EXPECT_EQ(j["rpe"], rpe);
}

}  // namespace
}  // namespace wb
