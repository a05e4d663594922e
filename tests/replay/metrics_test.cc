// Metrics on hand-made trajectories with known answers: association (evo
// sync), statistics (evo get_statistic), thesis eq. 1 and centralized RMSE,
// per-loop errors, APE with and without alignment, RPE.

#include "replay/metrics.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <stdexcept>

namespace wb {
namespace {

StampedPose MakePose(double stamp_s, const Eigen::Vector3d& position_m, double yaw_rad = 0.0) {
  StampedPose pose;
  pose.stamp_s = stamp_s;
  pose.T_world_robot.linear() =
      Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  pose.T_world_robot.translation() = position_m;
  return pose;
}

// 'n' poses on a 2 m radius circle at 0.3 m height, heading along the
// tangent, 10 Hz; 'turns' full circles.
Trajectory MakeCircle(int n, double turns = 1.0) {
  Trajectory circle;
  for (int k = 0; k < n; ++k) {
    const double a = 2.0 * M_PI * turns * k / n;
    circle.push_back(MakePose(0.1 * k, {2.0 * std::sin(a), 2.0 - 2.0 * std::cos(a), 0.3}, a));
  }
  return circle;
}

// T * trajectory: every pose moved by the same rigid transform (world frame).
Trajectory Transformed(const Trajectory& trajectory, const Eigen::Isometry3d& T) {
  Trajectory moved = trajectory;
  for (StampedPose& pose : moved) pose.T_world_robot = T * pose.T_world_robot;
  return moved;
}

Trajectory Shifted(const Trajectory& trajectory, const Eigen::Vector3d& offset_m) {
  return Transformed(trajectory, Eigen::Isometry3d(Eigen::Translation3d(offset_m)));
}

Trajectory Stamps(std::initializer_list<double> stamps_s) {
  Trajectory trajectory;
  for (double stamp_s : stamps_s) trajectory.push_back(MakePose(stamp_s, {stamp_s, 0.0, 0.0}));
  return trajectory;
}

std::vector<double> StampsOf(const Trajectory& trajectory) {
  std::vector<double> stamps_s;
  for (const StampedPose& pose : trajectory) stamps_s.push_back(pose.stamp_s);
  return stamps_s;
}

// --- association -----------------------------------------------------------

TEST(AssociateByStamp, PairsEqualStampsOneToOne) {
  const Trajectory reference = MakeCircle(20);
  const AssociatedTrajectories pairs = AssociateByStamp(reference, Shifted(reference, {1, 0, 0}));
  ASSERT_EQ(pairs.reference.size(), 20u);
  EXPECT_EQ(StampsOf(pairs.reference), StampsOf(pairs.estimate));
}

TEST(AssociateByStamp, DropsPosesFartherThanTheMaximumTimeDifference) {
  const AssociatedTrajectories pairs =
      AssociateByStamp(Stamps({1.0, 2.0, 3.0}), Stamps({1.005, 2.02, 3.01}));
  EXPECT_EQ(StampsOf(pairs.reference), (std::vector<double>{1.0, 3.0}));
  EXPECT_EQ(StampsOf(pairs.estimate), (std::vector<double>{1.005, 3.01}));
}

TEST(AssociateByStamp, MatchesNearestNeighboursAndMayReuseAPose) {
  // evo is not one-to-one: both estimate poses take reference pose 1.0.
  const AssociatedTrajectories pairs =
      AssociateByStamp(Stamps({0.0, 1.0, 2.0, 3.0}), Stamps({0.9, 1.1}), {0.2, 0.0});
  EXPECT_EQ(StampsOf(pairs.reference), (std::vector<double>{1.0, 1.0}));
  EXPECT_EQ(StampsOf(pairs.estimate), (std::vector<double>{0.9, 1.1}));
}

TEST(AssociateByStamp, BreaksTiesTowardsTheEarlierPoseLikeArgmin) {
  const AssociatedTrajectories pairs =
      AssociateByStamp(Stamps({1.0, 2.0, 3.0}), Stamps({1.5}), {0.5, 0.0});
  EXPECT_EQ(StampsOf(pairs.reference), (std::vector<double>{1.0}));
}

TEST(AssociateByStamp, SearchesFromTheShorterTrajectory) {
  // The longer estimate is searched from the reference: 2 pairs, not 4.
  const AssociatedTrajectories pairs =
      AssociateByStamp(Stamps({1.0, 2.0}), Stamps({0.95, 1.0, 1.05, 2.0}), {0.1, 0.0});
  EXPECT_EQ(StampsOf(pairs.reference), (std::vector<double>{1.0, 2.0}));
  EXPECT_EQ(StampsOf(pairs.estimate), (std::vector<double>{1.0, 2.0}));
}

TEST(AssociateByStamp, WithEqualLengthsSearchesFromTheEstimate) {
  // From the estimate: 1.0 and 1.05 both find reference 1.0. From the
  // reference it would be one pair.
  const AssociatedTrajectories pairs =
      AssociateByStamp(Stamps({1.0, 2.0, 3.0}), Stamps({1.0, 1.05, 5.0}), {0.1, 0.0});
  EXPECT_EQ(StampsOf(pairs.reference), (std::vector<double>{1.0, 1.0}));
  EXPECT_EQ(StampsOf(pairs.estimate), (std::vector<double>{1.0, 1.05}));
}

TEST(AssociateByStamp, AddsTheOffsetToEstimateStampsWhicheverIsLonger) {
  const AssociationOptions minus_five{0.01, -5.0};
  EXPECT_EQ(AssociateByStamp(Stamps({1, 2, 3}), Stamps({6, 7, 8}), minus_five).reference.size(),
            3u);
  EXPECT_EQ(AssociateByStamp(Stamps({1, 2}), Stamps({6, 7, 8}), minus_five).reference.size(), 2u);
  EXPECT_EQ(AssociateByStamp(Stamps({1, 2, 3}), Stamps({6, 7}), minus_five).reference.size(), 2u);
}

TEST(AssociateByStamp, FailsWhenNothingMatchesOrInputIsBad) {
  EXPECT_THROW(AssociateByStamp(Stamps({1, 2}), Stamps({5, 6})), std::runtime_error);
  EXPECT_THROW(AssociateByStamp(Stamps({}), Stamps({5, 6})), std::invalid_argument);
  EXPECT_THROW(AssociateByStamp(Stamps({2, 1}), Stamps({1, 2})), std::invalid_argument);
  EXPECT_THROW(AssociateByStamp(Stamps({1, 2}), Stamps({1, 2}), {-0.1, 0.0}),
               std::invalid_argument);
}

// --- statistics --------------------------------------------------------------

TEST(ComputeErrorStatistics, MatchesNumpyDefinitionsForAnEvenCount) {
  const ErrorStatistics s = ComputeErrorStatistics({4.0, 1.0, 3.0, 2.0});
  EXPECT_EQ(s.count, 4u);
  EXPECT_DOUBLE_EQ(s.mean_m, 2.5);
  EXPECT_DOUBLE_EQ(s.median_m, 2.5);           // mean of the two middle values
  EXPECT_DOUBLE_EQ(s.std_m, std::sqrt(1.25));  // population std, ddof = 0
  EXPECT_DOUBLE_EQ(s.rmse_m, std::sqrt(7.5));
  EXPECT_DOUBLE_EQ(s.sse_m2, 30.0);
  EXPECT_DOUBLE_EQ(s.min_m, 1.0);
  EXPECT_DOUBLE_EQ(s.max_m, 4.0);
}

TEST(ComputeErrorStatistics, TakesTheMiddleValueForAnOddCountAndRejectsNone) {
  EXPECT_DOUBLE_EQ(ComputeErrorStatistics({3.0, 10.0, 1.0}).median_m, 3.0);
  EXPECT_THROW(ComputeErrorStatistics({}), std::invalid_argument);
}

TEST(ComputeErrorStatistics, RejectsAnErrorThatIsNotFinite) {
  EXPECT_THROW(ComputeErrorStatistics({1.0, std::nan(""), 2.0}), std::invalid_argument);
  EXPECT_THROW(ComputeErrorStatistics({1.0, INFINITY}), std::invalid_argument);
}

TEST(ComputeStreamedErrorStatistics, FindsTheExactMedianOfMoreErrorsThanItHolds) {
  // Errors in passes (a long replay's, read from disk): the median narrows a
  // histogram, so it must stay exact when many errors share a bin or a value
  // and when the middle ranks fall in different bins.
  std::mt19937_64 random(7);
  std::vector<double> errors;
  for (size_t i = 0; i < 3 * kMaxErrorsHeld; ++i) {
    const uint64_t draw = random();
    // A third the same value, a third a few near-equal ones, a third spread.
    errors.push_back(i % 3 == 0 ? 0.25 : i % 3 == 1 ? 0.25 + 1e-15 * double(draw % 5) : double(draw % 1000003) * 1e-6);
  }
  for (size_t count : {errors.size(), errors.size() - 1}) {
    std::vector<double> sorted(errors.begin(), errors.begin() + static_cast<std::ptrdiff_t>(count));
    std::sort(sorted.begin(), sorted.end());
    const double median = count % 2 ? sorted[count / 2] : (sorted[count / 2 - 1] + sorted[count / 2]) / 2.0;
    const ErrorStatistics s = ComputeStreamedErrorStatistics([&](const std::function<void(double)>& visit) {
      for (size_t i = 0; i < count; ++i) visit(errors[i]);
    });
    EXPECT_EQ(s.count, count);
    EXPECT_EQ(s.median_m, median) << count << " errors";
    EXPECT_EQ(s.min_m, sorted.front());
    EXPECT_EQ(s.max_m, sorted.back());
  }
  // The two middle ranks in different bins, with the rest far out.
  std::vector<double> split(2 * kMaxErrorsHeld, 1000.0);
  std::fill(split.begin(), split.begin() + static_cast<std::ptrdiff_t>(kMaxErrorsHeld) - 1, 0.0);
  split[kMaxErrorsHeld - 1] = 1.0;
  split[kMaxErrorsHeld] = 3.0;
  const ErrorStatistics s = ComputeStreamedErrorStatistics([&](const std::function<void(double)>& visit) {
    for (double e : split) visit(e);
  });
  EXPECT_EQ(s.median_m, 2.0);
}

// --- thesis errors -------------------------------------------------------------

TEST(ComputeThesisErrors, ConstantOffsetGivesTheXyOffsetAndZeroCentralizedError) {
  const Trajectory reference = MakeCircle(50);
  // z offset and a different heading must not count: eq. 1 uses x and y only.
  Trajectory estimate = Shifted(reference, {0.3, -0.4, 0.7});
  for (StampedPose& pose : estimate)
    pose.T_world_robot.rotate(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()));
  const ThesisErrors errors = ComputeThesisErrors(reference, estimate);
  EXPECT_EQ(errors.count, 50u);
  EXPECT_NEAR(errors.rmse_m, 0.5, 1e-12);
  EXPECT_NEAR(errors.centralized_rmse_m, 0.0, 1e-12);
}

TEST(ComputeThesisErrors, EvaluatesEquationOneByHand) {
  // Differences (1, 0), (0, 2), (2, 2): sqrt((1 + 4 + 8) / 3).
  const Trajectory reference = {MakePose(0, {0, 0, 0}), MakePose(1, {1, 1, 0}),
                                MakePose(2, {2, 0, 0})};
  const Trajectory estimate = {MakePose(0, {1, 0, 0}), MakePose(1, {1, 3, 0}),
                               MakePose(2, {4, 2, 0})};
  const ThesisErrors errors = ComputeThesisErrors(reference, estimate);
  EXPECT_DOUBLE_EQ(errors.rmse_m, std::sqrt(13.0 / 3.0));
  // Mean difference (1, 4/3); residuals (0, -4/3), (-1, 2/3), (1, 2/3): sqrt((16/9 + 1 + 4/9 + 1 +
  // 4/9) / 3).
  EXPECT_DOUBLE_EQ(errors.centralized_rmse_m,
                   std::sqrt((16.0 / 9 + 1 + 4.0 / 9 + 1 + 4.0 / 9) / 3));
}

TEST(ComputeThesisErrors, CentralizedErrorKeepsRotationError) {
  // Rotating the path about its start keeps a shape error after centring.
  const Trajectory reference = MakeCircle(40);
  const Eigen::Isometry3d rotation(Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitZ()));
  const ThesisErrors errors = ComputeThesisErrors(reference, Transformed(reference, rotation));
  EXPECT_GT(errors.centralized_rmse_m, 0.1);
  EXPECT_LT(errors.centralized_rmse_m, errors.rmse_m);
}

TEST(ComputeThesisErrors, RejectsUnassociatedInput) {
  EXPECT_THROW(ComputeThesisErrors(MakeCircle(3), MakeCircle(4)), std::invalid_argument);
  EXPECT_THROW(ComputeThesisErrors({}, {}), std::invalid_argument);
}

TEST(ImprovementOverOdometryPercent, ReproducesThesisTable4) {
  // The table prints errors rounded to 5 decimals and percentages computed
  // before rounding, hence 0.01 percentage points of slack.
  // Circle track, 1. loop: odom 0.43022 m, SLAM 0.63352 m, -47.26 %.
  EXPECT_NEAR(ImprovementOverOdometryPercent(0.43022, 0.63352), -47.26, 0.01);
  // Line track, final loop: odom 0.49449 m, SLAM 0.37244 m, 24.68 %.
  EXPECT_NEAR(ImprovementOverOdometryPercent(0.49449, 0.37244), 24.68, 0.01);
  EXPECT_THROW(ImprovementOverOdometryPercent(0.0, 0.1), std::invalid_argument);
}

// --- per loop ---------------------------------------------------------------------

TEST(ComputeThesisErrorsPerLoop, ScoresThePathUpToEachLoopEndAndEachLoopAlone) {
  // Three loops of 20 poses (stamps 0.0..5.9 s); the estimate is off by 0.1,
  // 0.2 and 0.3 m in x during loops 0, 1 and 2.
  const Trajectory reference = MakeCircle(60, 3.0);
  Trajectory estimate = reference;
  for (size_t i = 0; i < estimate.size(); ++i) {
    estimate[i].T_world_robot.translation().x() += 0.1 * double(i / 20 + 1);
  }
  const std::vector<LoopErrors> loops =
      ComputeThesisErrorsPerLoop(reference, estimate, {1.95, 3.95, 5.95});
  ASSERT_EQ(loops.size(), 3u);
  EXPECT_EQ(loops[2].end_stamp_s, 5.95);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(loops[k].loop_only.count, 20u) << "loop " << k;
    EXPECT_EQ(loops[k].up_to_loop_end.count, 20u * (k + 1)) << "loop " << k;
    EXPECT_NEAR(loops[k].loop_only.rmse_m, 0.1 * (k + 1), 1e-12) << "loop " << k;
    EXPECT_NEAR(loops[k].loop_only.centralized_rmse_m, 0.0, 1e-12) << "loop " << k;
  }
  EXPECT_NEAR(loops[0].up_to_loop_end.rmse_m, 0.1, 1e-12);
  EXPECT_NEAR(loops[1].up_to_loop_end.rmse_m, std::sqrt((0.01 + 0.04) / 2), 1e-12);
  EXPECT_NEAR(loops[2].up_to_loop_end.rmse_m, std::sqrt((0.01 + 0.04 + 0.09) / 3), 1e-12);
  // Up to loop 1 the x offsets are 0.1 and 0.2 in equal parts: centred, +-0.05.
  EXPECT_NEAR(loops[1].up_to_loop_end.centralized_rmse_m, 0.05, 1e-12);
}

TEST(ComputeThesisErrorsPerLoop, CountsAPoseAtTheBoundaryInTheLoopItEnds) {
  const Trajectory path = Stamps({0, 1, 2, 3});
  const std::vector<LoopErrors> loops = ComputeThesisErrorsPerLoop(path, path, {1.0, 3.0});
  EXPECT_EQ(loops[0].loop_only.count, 2u);
  EXPECT_EQ(loops[1].loop_only.count, 2u);
}

TEST(ComputeThesisErrorsPerLoop, RejectsEmptyLoopsAndUnorderedEnds) {
  const Trajectory path = Stamps({0, 1, 2, 3});
  EXPECT_THROW(ComputeThesisErrorsPerLoop(path, path, {1.0, 1.5}), std::invalid_argument);
  EXPECT_THROW(ComputeThesisErrorsPerLoop(path, path, {2.0, 1.0}), std::invalid_argument);
  EXPECT_THROW(ComputeThesisErrorsPerLoop(path, path, {}), std::invalid_argument);
}

// --- APE ------------------------------------------------------------------------------

TEST(ComputeApe, WithoutAlignmentAConstantOffsetGivesItsLength) {
  const Trajectory reference = MakeCircle(30);
  const ApeResult ape = ComputeApe(reference, Shifted(reference, {0.3, -0.4, 0.7}));
  EXPECT_NEAR(ape.stats.rmse_m, std::sqrt(0.74), 1e-12);
  EXPECT_NEAR(ape.stats.std_m, 0.0, 1e-12);
  EXPECT_EQ(ape.errors_m.size(), 30u);
  EXPECT_EQ(ape.scale, 1.0);
}

TEST(ComputeApe, ProjectedToXyWithoutAlignmentEqualsThesisEquationOne) {
  const Trajectory reference = MakeCircle(30);
  const Trajectory estimate =
      Transformed(reference, Eigen::Translation3d(0.1, 0.2, 0.5) *
                                 Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitZ()));
  EXPECT_NEAR(ComputeApe(reference, estimate, {Alignment::kNone, false, true}).stats.rmse_m,
              ComputeThesisErrors(reference, estimate).rmse_m, 1e-12);
}

TEST(ComputeApe, Se3AlignmentRemovesARotationAboutTheStart) {
  const Trajectory reference = MakeCircle(40);
  // Rotation about the first position (0, 0, 0.3), tilted out of the plane.
  const Eigen::Vector3d start = reference[0].T_world_robot.translation();
  const Eigen::Isometry3d about_start =
      Eigen::Translation3d(start) *
      Eigen::AngleAxisd(0.4, Eigen::Vector3d(0.2, 0.1, 1.0).normalized()) *
      Eigen::Translation3d(-start);
  const Trajectory estimate = Transformed(reference, about_start);
  EXPECT_GT(ComputeApe(reference, estimate).stats.rmse_m, 0.3);
  const ApeResult aligned = ComputeApe(reference, estimate, {Alignment::kSe3, false, false});
  EXPECT_LT(aligned.stats.max_m, 1e-9);
  EXPECT_LT((aligned.T_reference_estimate.matrix() - about_start.inverse().matrix()).norm(), 1e-9);
}

TEST(ComputeApe, Sim3AlignmentRecoversTheScale) {
  const Trajectory reference = MakeCircle(40);
  Trajectory estimate =
      Transformed(reference, Eigen::Isometry3d(Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitY())));
  for (StampedPose& pose : estimate) pose.T_world_robot.translation() *= 2.5;
  EXPECT_GT(ComputeApe(reference, estimate, {Alignment::kSe3, false, false}).stats.rmse_m, 0.5);
  const ApeResult sim3 = ComputeApe(reference, estimate, {Alignment::kSe3, true, false});
  EXPECT_LT(sim3.stats.max_m, 1e-9);
  EXPECT_NEAR(sim3.scale, 0.4, 1e-12);
}

TEST(ComputeApe, Se2AlignmentRemovesAPlanarMotionButLeavesZ) {
  const Trajectory reference = MakeCircle(40);
  const Trajectory estimate =
      Transformed(reference, Eigen::Translation3d(1.0, -2.0, 0.25) *
                                 Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()));
  const ApeResult se2 = ComputeApe(reference, estimate, {Alignment::kSe2, false, false});
  EXPECT_NEAR(se2.stats.min_m, 0.25, 1e-9);
  EXPECT_NEAR(se2.stats.max_m, 0.25, 1e-9);
  EXPECT_NEAR(se2.T_reference_estimate.translation().z(), 0.0, 0.0);
  EXPECT_LT(ComputeApe(reference, estimate, {Alignment::kSe2, false, true}).stats.max_m, 1e-9);
}

TEST(ComputeApe, RejectsDegeneratePositionsAndScaleWithoutAlignment) {
  // Collinear points fix no rotation about their line in 3-D, but do in 2-D.
  const Trajectory line = Stamps({0, 1, 2, 3});
  EXPECT_THROW(ComputeApe(line, line, {Alignment::kSe3, false, false}), std::runtime_error);
  EXPECT_NO_THROW(ComputeApe(line, line, {Alignment::kSe2, false, false}));
  const Trajectory point = {MakePose(0, {1, 1, 0}), MakePose(1, {1, 1, 0})};
  EXPECT_THROW(ComputeApe(point, point, {Alignment::kSe2, false, false}), std::runtime_error);
  EXPECT_THROW(ComputeApe(line, line, {Alignment::kNone, true, false}), std::invalid_argument);
}

// --- RPE ---------------------------------------------------------------------------------

TEST(ComputeRpe, MeasuresTheStepLengthError) {
  // Reference steps 1 m along x, the estimate 1.1 m: 0.1 m per frame pair.
  Trajectory reference, estimate;
  for (int k = 0; k < 11; ++k) {
    reference.push_back(MakePose(k, {1.0 * k, 0, 0}));
    estimate.push_back(MakePose(k, {1.1 * k, 0, 0}));
  }
  const RpeResult rpe = ComputeRpe(reference, estimate);
  EXPECT_EQ(rpe.stats.count, 10u);
  EXPECT_NEAR(rpe.stats.rmse_m, 0.1, 1e-12);
  EXPECT_NEAR(rpe.stats.std_m, 0.0, 1e-12);

  const RpeResult delta3 = ComputeRpe(reference, estimate, {3, false});
  EXPECT_EQ(delta3.stats.count, 3u);  // (0,3) (3,6) (6,9)
  EXPECT_NEAR(delta3.stats.mean_m, 0.3, 1e-12);
  EXPECT_EQ(ComputeRpe(reference, estimate, {3, true}).stats.count, 8u);  // (0,3) ... (7,10)
}

TEST(ComputeRpe, ComparesRelativeMotionsInTheRobotFrame) {
  // The estimate turns 90 degrees at pose 1 and then steps 1 m forward in its
  // own frame, as the reference does in its own: consecutive pairs agree.
  const Trajectory reference = {MakePose(0, {0, 0, 0}), MakePose(1, {1, 0, 0}),
                                MakePose(2, {2, 0, 0})};
  const Trajectory estimate = {MakePose(0, {0, 0, 0}), MakePose(1, {1, 0, 0}, M_PI / 2),
                               MakePose(2, {1, 1, 0}, M_PI / 2)};
  const RpeResult rpe = ComputeRpe(reference, estimate);
  ASSERT_EQ(rpe.errors_m.size(), 2u);
  EXPECT_NEAR(rpe.errors_m[0], 0.0, 1e-12);
  EXPECT_NEAR(rpe.errors_m[1], 0.0, 1e-12);
  // Pair (0, 2) sees the turn: relative translation (1, 1) against (2, 0).
  EXPECT_NEAR(ComputeRpe(reference, estimate, {2, false}).errors_m[0], std::sqrt(2.0), 1e-12);
}

TEST(ComputeRpe, IsUnchangedByARigidMotionOfTheEstimate) {
  const Trajectory reference = MakeCircle(30);
  const Trajectory estimate =
      Transformed(reference, Eigen::Translation3d(5, -3, 1) *
                                 Eigen::AngleAxisd(2.0, Eigen::Vector3d(1, 2, 3).normalized()));
  EXPECT_LT(ComputeRpe(reference, estimate).stats.max_m, 1e-12);
}

TEST(ComputeRpe, RejectsTooFewPosesAndABadDelta) {
  const Trajectory path = Stamps({0, 1, 2});
  EXPECT_THROW(ComputeRpe(path, path, {3, false}), std::invalid_argument);
  EXPECT_THROW(ComputeRpe(path, path, {0, false}), std::invalid_argument);
}

}  // namespace
}  // namespace wb
