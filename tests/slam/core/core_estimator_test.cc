#include "slam/core/core_estimator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "slam/estimator.h"

namespace wb {
namespace {

// A line track over a repeated pattern: identical diamond-shaped boxes every
// 0.5 m, driven forward to x = 7 m, back in reverse and forward again (core
// compares passes driven the same way). Odometry is exact but for a 0.35 m
// slip at the first turn-around, so on the second forward pass it puts the
// robot 0.35 m ahead of where it was on the first: the nearest-looking box is
// the neighbour of the right one (0.15 m away), the right one 0.35 m.
// Every whisker also reports its raw field (for place recognition): 0.5 at
// rest, 0.8 along x and 0.3 along y in contact, plus seeded noise of +-0.005.
struct SyntheticRun {
  std::vector<EstimatorFrame> frames;
  std::vector<Eigen::Isometry3d> T_world_robot;
};

constexpr double kBoxSpacing_m = 0.5;

bool OnABox(double x_m, double y_m) {
  for (int k = 0; k < 17; ++k) {  // x = 1 .. 9 m: the pattern runs on past the turn-around
    if (std::abs(x_m - (1.0 + kBoxSpacing_m * k)) + std::abs(y_m) < 0.15) return true;
  }
  return false;
}

// The synthetic whisker field: 5 arrays of 8 tips on a 7.5 x 5 cm grid, 0.1 m up.
constexpr int kGridWhiskers = 40;
Eigen::Vector3d GridTipRobot(int whisker) {
  return {-0.2625 + 0.075 * (whisker % 8), -0.1 + 0.05 * (whisker / 8), 0.1};
}

Eigen::Isometry3d AtX(double x_m) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation().x() = x_m;
  return T;
}

SyntheticRun RepeatedPatternRun() {
  SyntheticRun run;
  const double step_m = 0.2 / 100.0;  // 0.2 m/s at 100 Hz
  double x_m = 0.0, odom_x_m = 0.0;
  std::mt19937_64 rng(7);
  const auto noise_01 = [&rng] { return static_cast<float>(0.01 * (static_cast<double>(rng() >> 11) * 0x1.0p-53 - 0.5)); };
  const int out_frames = static_cast<int>(7.0 / step_m);
  for (int i = 0; i < 3 * out_frames; ++i) {
    const bool reverse = i >= out_frames && i < 2 * out_frames;
    if (i > 0) {
      x_m += reverse ? -step_m : step_m;
      odom_x_m += reverse ? -step_m : step_m;
      if (i == out_frames) odom_x_m += 0.35;
    }
    EstimatorFrame frame;
    frame.stamp_ns = static_cast<int64_t>(i) * 10000000;
    frame.T_odom_robot = AtX(odom_x_m);
    for (int whisker = 0; whisker < kGridWhiskers; ++whisker) {
      const Eigen::Vector3d tip_robot_m = GridTipRobot(whisker);
      const bool touching = OnABox(x_m + tip_robot_m.x(), tip_robot_m.y());
      if (touching) frame.contacts.push_back({whisker, tip_robot_m});
      NormalisedReading reading;
      reading.whisker = whisker;
      reading.field_01 = {(touching ? 0.8f : 0.5f) + noise_01(), (touching ? 0.3f : 0.5f) + noise_01(),
                          0.5f + noise_01()};
      frame.readings.push_back(reading);
    }
    run.frames.push_back(frame);
    run.T_world_robot.push_back(AtX(x_m));
  }
  return run;
}

// Accepted closures whose relative pose is off the truth by more than the
// replay's 0.2 m / 5 deg.
int FalseClosures(const Estimator& estimator, const SyntheticRun& run) {
  int wrong = 0;
  for (const LoopClosure& c : estimator.AcceptedLoopClosures()) {
    const Eigen::Isometry3d& from = run.T_world_robot[static_cast<size_t>(c.from_stamp_ns / 10000000)];
    const Eigen::Isometry3d& to = run.T_world_robot[static_cast<size_t>(c.to_stamp_ns / 10000000)];
    const Eigen::Isometry3d error = (from.inverse() * to).inverse() * c.T_from_to;
    if (error.translation().norm() > 0.2 || Eigen::AngleAxisd(error.rotation()).angle() > 5.0 * M_PI / 180.0) ++wrong;
  }
  return wrong;
}

std::vector<Eigen::Isometry3d> OptimisedTrajectory(const Estimator& estimator) {
  std::vector<Eigen::Isometry3d> T_world_robot;
  EXPECT_TRUE(estimator.VisitOptimisedTrajectory([&](const Eigen::Isometry3d& T) { T_world_robot.push_back(T); }));
  return T_world_robot;
}

std::unique_ptr<Estimator> Replayed(const SyntheticRun& run, const nlohmann::json& overrides) {
  std::unique_ptr<Estimator> estimator = MakeEstimator("core", 0.01, overrides);
  for (const EstimatorFrame& frame : run.frames) estimator->Process(frame);
  return estimator;
}

// Shuttling over an irregular row of the same boxes (no two gaps alike, so
// every scan fits one place only): forward over 4 m, back in reverse, and so
// on for `legs` legs, then (after an odd number of legs) on forward over
// `bare_stretch_m` with nothing to touch. The forward legs are the passes core
// compares; frames of leg k are [k * kShuttleLegFrames, (k + 1) * kShuttleLegFrames).
// The odometry is exact but for a gyro bias: its heading turns at `gyro_bias_radps`,
// or, with `bias_ramps`, at a rate growing from 0 at the start to that at the end.
constexpr int kShuttleLegFrames = 2000;  // 4 m at 0.2 m/s, 100 Hz

bool OnAnIrregularBox(double x_m, double y_m) {
  for (const double box_x_m : {0.9, 1.45, 2.35, 2.75, 3.6}) {
    if (std::abs(x_m - box_x_m) + std::abs(y_m) < 0.15) return true;
  }
  return false;
}

SyntheticRun ShuttleRun(int legs, double gyro_bias_radps = 0.0, double bare_stretch_m = 0.0,
                        bool bias_ramps = false) {
  SyntheticRun run;
  const double step_m = 4.0 / kShuttleLegFrames;
  const int frames = legs * kShuttleLegFrames + static_cast<int>(bare_stretch_m / step_m);
  double x_m = 0.0;
  Eigen::Vector2d odom_m = Eigen::Vector2d::Zero();
  double odom_yaw_rad = 0.0;
  for (int i = 0; i < frames; ++i) {
    const bool reverse = i < legs * kShuttleLegFrames && (i / kShuttleLegFrames) % 2 == 1;
    if (i > 0 && i % kShuttleLegFrames != 0) {
      const double signed_step_m = reverse ? -step_m : step_m;
      x_m += signed_step_m;
      odom_yaw_rad += (bias_ramps ? gyro_bias_radps * i / frames : gyro_bias_radps) * 0.01;
      odom_m += signed_step_m * Eigen::Vector2d(std::cos(odom_yaw_rad), std::sin(odom_yaw_rad));
    }
    EstimatorFrame frame;
    frame.stamp_ns = static_cast<int64_t>(i) * 10000000;
    frame.T_odom_robot = Eigen::Translation3d(odom_m.x(), odom_m.y(), 0.0) *
                         Eigen::AngleAxisd(odom_yaw_rad, Eigen::Vector3d::UnitZ());
    for (int whisker = 0; whisker < kGridWhiskers; ++whisker) {
      const Eigen::Vector3d tip_robot_m = GridTipRobot(whisker);
      if (OnAnIrregularBox(x_m + tip_robot_m.x(), tip_robot_m.y())) frame.contacts.push_back({whisker, tip_robot_m});
    }
    run.frames.push_back(frame);
    run.T_world_robot.push_back(AtX(x_m));
  }
  return run;
}

// Accepted closures from a node of leg `from_leg` to one of leg `to_leg`.
int ClosuresBetweenLegs(const Estimator& estimator, int from_leg, int to_leg) {
  const auto leg = [](int64_t stamp_ns) { return static_cast<int>(stamp_ns / 10000000 / kShuttleLegFrames); };
  int count = 0;
  for (const LoopClosure& c : estimator.AcceptedLoopClosures()) {
    count += leg(c.from_stamp_ns) == from_leg && leg(c.to_stamp_ns) == to_leg;
  }
  return count;
}

TEST(CoreEstimator, OlderPassesTakeTurnsWithTheMostRecentOnesAsLoopCandidates) {
  // Forward passes are legs 0, 2, 4, 6 and 8. Leg 8 has four earlier ones and
  // three are tested (loop_max_candidates): legs 6 and 4, and 2 or 0 in turn.
  // Without merging revisits, which would leave only the first pass of each direction.
  const SyntheticRun run = ShuttleRun(9);
  const auto in_turn = Replayed(run, {{"merge_revisits", false}});
  EXPECT_EQ(FalseClosures(*in_turn, run), 0);
  EXPECT_GT(ClosuresBetweenLegs(*in_turn, 6, 8), 0);
  EXPECT_GT(ClosuresBetweenLegs(*in_turn, 0, 8), 0);
  const auto recent_only = Replayed(run, {{"loop_older_passes_in_turn", false}, {"merge_revisits", false}});
  EXPECT_GT(ClosuresBetweenLegs(*recent_only, 2, 8), 0);
  EXPECT_EQ(ClosuresBetweenLegs(*recent_only, 0, 8), 0);
}

TEST(CoreEstimator, TheGyroBiasTheLoopsMeasureKeepsTheHeadingOnAStretchWithNothingToTouch) {
  // 2e-3 rad/s (the bias an hour of walk leaves, docs/performance.md), and an
  // odometry model that knows it: 0.08 rad between two forward passes, and
  // 0.06 rad over the 6 m bare stretch unless the bias is taken out.
  constexpr int kLegs = 13;
  const SyntheticRun run = ShuttleRun(kLegs, 2e-3, 6.0);
  // A full graph: merged revisits hold the heading between passes by themselves.
  const nlohmann::json gyro = {{"odom_sigma_yaw_per_s", 2e-3}, {"merge_revisits", false}};
  nlohmann::json gyro_without_drift = gyro;
  gyro_without_drift["heading_drift_estimation"] = false;
  const auto with_drift = Replayed(run, gyro);
  const auto without = Replayed(run, gyro_without_drift);
  // The heading the bare stretch adds to the estimate's error.
  const auto stretch_heading_error_rad = [&run](const Estimator& estimator) {
    const std::vector<Eigen::Isometry3d> T_world_robot = OptimisedTrajectory(estimator);
    const auto yaw_error_rad = [&](size_t i) {
      const Eigen::AngleAxisd error((run.T_world_robot[i].inverse() * T_world_robot[i]).rotation());
      return error.angle() * error.axis().z();
    };
    return yaw_error_rad(T_world_robot.size() - 1) - yaw_error_rad(kLegs * kShuttleLegFrames - 1);
  };
  EXPECT_EQ(FalseClosures(*with_drift, run), 0);
  EXPECT_LT(std::abs(stretch_heading_error_rad(*with_drift)), 0.01);
  EXPECT_GT(std::abs(stretch_heading_error_rad(*without)), 0.05);
  // And with the drift taken out the passes keep meeting within the loop search.
  EXPECT_GT(with_drift->AcceptedLoopClosures().size(), 4 * without->AcceptedLoopClosures().size());
}

TEST(CoreEstimator, AGyroBiasThatWalksAsTheOdometryModelExpectsKeepsTheLateLoops) {
  // From 0 to 2e-3 rad/s over the 260 s of 13 legs: 1.24e-4 rad/s/sqrt(s) of
  // walk reaches it at the end. A model that holds the start bias (2.4e-4
  // rad/s) for the whole run trusts the late odometry edges too much, and
  // the robust loss gives up the loop edges that disagree with them.
  constexpr int kLegs = 13;
  const SyntheticRun run = ShuttleRun(kLegs, 2e-3, 0.0, /*bias_ramps=*/true);
  const auto walking = Replayed(run, {{"odom_bias_walk_radps_per_sqrt_s", 2e-3 / std::sqrt(260.0)}});
  const auto constant = Replayed(run, {{"odom_bias_walk_radps_per_sqrt_s", 0.0}});
  EXPECT_EQ(FalseClosures(*walking, run), 0);
  const auto late_closures = [](const Estimator& estimator) {
    int count = 0;
    for (int leg = 8; leg < kLegs; leg += 2) {
      for (int earlier = 0; earlier < leg; earlier += 2) count += ClosuresBetweenLegs(estimator, earlier, leg);
    }
    return count;
  };
  EXPECT_GT(late_closures(*walking), 2 * late_closures(*constant));
}

TEST(CoreEstimator, ALoopCandidateOnARepeatedPatternIsRejectedNotClosedFalsely) {
  const SyntheticRun run = RepeatedPatternRun();
  const auto estimator = Replayed(run, nlohmann::json::object());
  EXPECT_GT(estimator->RejectedLoopClosures(), 0);
  EXPECT_EQ(FalseClosures(*estimator, run), 0);
}

TEST(CoreEstimator, WithoutTheAmbiguityTestTheSameRunClosesAFalseLoop) {
  // Shows that the previous test guards something: the fit alone is fooled.
  const SyntheticRun run = RepeatedPatternRun();
  const auto estimator = Replayed(run, {{"ambiguity_restarts", 0}});
  EXPECT_GT(FalseClosures(*estimator, run), 0);
}

TEST(CoreEstimator, WithATinyPlaceThresholdALoopTheGeometryAcceptsIsRejectedByRecognition) {
  const SyntheticRun run = RepeatedPatternRun();
  const auto geometry_only = Replayed(run, {{"ambiguity_restarts", 0}});
  ASSERT_FALSE(geometry_only->AcceptedLoopClosures().empty());
  EXPECT_EQ(geometry_only->Statistics().at("loop_candidates_rejected_by_place_recognition").get<int>(), 0);
  // The noise alone keeps every score above 1e-6.
  const auto gated = Replayed(run, {{"ambiguity_restarts", 0}, {"place_threshold", 1e-6}});
  EXPECT_TRUE(gated->AcceptedLoopClosures().empty());
  const int by_recognition = gated->Statistics().at("loop_candidates_rejected_by_place_recognition").get<int>();
  EXPECT_GT(by_recognition, 0);
  EXPECT_EQ(gated->RejectedLoopClosures(), by_recognition);  // recognition comes before ICP
}

TEST(CoreEstimator, APlaceThresholdEveryScoreMeetsLeavesTheGeometrysDecisions) {
  // Fields are 0..1, so every score of two touching templates is at most 1.
  const SyntheticRun run = RepeatedPatternRun();
  const auto geometry_only = Replayed(run, {{"ambiguity_restarts", 0}});
  const auto gated = Replayed(run, {{"ambiguity_restarts", 0}, {"place_threshold", 1.0}});
  EXPECT_EQ(gated->AcceptedLoopClosures().size(), geometry_only->AcceptedLoopClosures().size());
  EXPECT_EQ(gated->RejectedLoopClosures(), geometry_only->RejectedLoopClosures());
  EXPECT_EQ(gated->Statistics().at("loop_candidates_rejected_by_place_recognition").get<int>(), 0);
  EXPECT_EQ(gated->Map(), geometry_only->Map());
}

TEST(CoreEstimator, ThePlaceTestIsOffByDefaultAndSetByName) {
  EXPECT_EQ(MakeEstimator("core", 0.01)->Parameters().at("place_threshold").get<double>(), 0.0);
  const auto core = MakeEstimator("core", 0.01, {{"place_threshold", 0.05}, {"place_window_frames", 3}});
  EXPECT_DOUBLE_EQ(core->Parameters().at("place_threshold").get<double>(), 0.05);
  EXPECT_EQ(core->Parameters().at("place_window_frames").get<int>(), 3);
}

TEST(CoreEstimator, ReturnsAnOptimisedPoseForEveryFrameAndTheSameOnesEveryRun) {
  const SyntheticRun run = RepeatedPatternRun();
  const auto a = Replayed(run, nlohmann::json::object());
  const auto b = Replayed(run, nlohmann::json::object());
  const std::vector<Eigen::Isometry3d> ta = OptimisedTrajectory(*a);
  const std::vector<Eigen::Isometry3d> tb = OptimisedTrajectory(*b);
  ASSERT_EQ(ta.size(), run.frames.size());
  ASSERT_EQ(tb.size(), run.frames.size());
  for (size_t i = 0; i < ta.size(); ++i) ASSERT_TRUE(ta[i].matrix() == tb[i].matrix()) << "frame " << i;
  EXPECT_EQ(a->Map(), b->Map());
}

// The largest distance of an optimised frame pose from the truth.
double WorstFrameError_m(const Estimator& estimator, const SyntheticRun& run) {
  const std::vector<Eigen::Isometry3d> T_world_robot = OptimisedTrajectory(estimator);
  double worst_m = 0.0;
  for (size_t i = 0; i < T_world_robot.size(); ++i) {
    worst_m = std::max(worst_m, (T_world_robot[i].translation() - run.T_world_robot[i].translation()).norm());
  }
  return worst_m;
}

TEST(CoreEstimator, MergingRevisitsStopsThePoseGraphGrowingWithTheRunAndKeepsTheEstimate) {
  // A gyro bias the loop closures must hold, over 9 and over 17 legs of the same shuttle.
  const SyntheticRun short_run = ShuttleRun(9, 5e-4);
  const SyntheticRun long_run = ShuttleRun(17, 5e-4);
  const auto merged_short = Replayed(short_run, nlohmann::json::object());
  const auto merged_long = Replayed(long_run, nlohmann::json::object());
  const auto full_short = Replayed(short_run, {{"merge_revisits", false}});
  const auto full_long = Replayed(long_run, {{"merge_revisits", false}});
  const auto graph_nodes = [](const Estimator& e) { return e.Statistics().at("graph_nodes").get<int>(); };
  const auto graph_edges = [](const Estimator& e) { return e.Statistics().at("graph_edges").get<int>(); };
  const int more_legs = 8;
  // The full graph grows by a leg's nodes (about 17) per leg.
  ASSERT_GT(graph_nodes(*full_long) - graph_nodes(*full_short), 10 * more_legs);
  EXPECT_LE(graph_nodes(*merged_long), graph_nodes(*merged_short) + 2);
  EXPECT_LT(graph_edges(*merged_long) - graph_edges(*merged_short), more_legs) << "less than an edge per leg";
  EXPECT_EQ(FalseClosures(*merged_long, long_run), 0);
  // Revisits fused into the map must not let it drift from pass to pass.
  EXPECT_LT(WorstFrameError_m(*merged_long, long_run), WorstFrameError_m(*full_long, long_run) + 0.01);
  EXPECT_LT(WorstFrameError_m(*merged_long, long_run), WorstFrameError_m(*merged_short, short_run) + 0.01);
}

TEST(CoreEstimator, WithoutContactsTheEstimateIsTheOdometry) {
  const SyntheticRun run = RepeatedPatternRun();
  std::unique_ptr<Estimator> estimator = MakeEstimator("core", 0.01, nlohmann::json::object());
  for (EstimatorFrame frame : run.frames) {
    frame.contacts.clear();
    const Eigen::Isometry3d T = estimator->Process(frame);
    ASSERT_LT((T.translation() - frame.T_odom_robot.translation()).norm(), 1e-12);
  }
  EXPECT_TRUE(estimator->AcceptedLoopClosures().empty());
  EXPECT_TRUE(estimator->Map().empty());
}

}  // namespace
}  // namespace wb
