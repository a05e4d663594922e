#include "slam/core/heading_drift_tracker.h"

#include <gtest/gtest.h>

#include <functional>

#include "tests/slam/why_invalid.h"

namespace wb {
namespace core {
namespace {

// A node a second for 'seconds' s, driving straight by the odometry, at the
// heading the graph gives it: the odometry's plus correction_rad(t).
NodeGraph Straight(int seconds, const std::function<double(double)>& correction_rad) {
  NodeGraph g;
  for (int t = 0; t < seconds; ++t) {
    Node node;
    node.id = t;
    node.stamp_ns = static_cast<int64_t>(t) * 1000000000;
    g.nodes.push_back(node);
    g.graph.AddNode({0.1 * t, 0.0, correction_rad(t)});
  }
  return g;
}

// 1e-3 rad/s of drift for 100 s, then -2e-3 rad/s.
double TurnsBack(double t_s) { return t_s < 100.0 ? 1e-3 * t_s : 0.1 - 2e-3 * (t_s - 100.0); }

// The drift rate the tracker now applies.
double RateRadps(const HeadingDriftTracker& tracker) { return tracker.YawAdjustRad(1000000000, 0.0); }

TEST(HeadingDriftTracker, AppliesTheDriftRateTheLoopClosuresMeasured) {
  const NodeGraph g = Straight(200, [](double t_s) { return 1e-3 * t_s; });
  HeadingDriftTracker tracker{HeadingDriftTrackerOptions{}};
  EXPECT_EQ(RateRadps(tracker), 0.0);  // nothing fitted yet
  tracker.Update(g, 199);
  EXPECT_NEAR(RateRadps(tracker), 1e-3, 5e-5);
}

TEST(HeadingDriftTracker, DoesNothingWithTheEstimationOff) {
  const NodeGraph g = Straight(200, [](double t_s) { return 1e-3 * t_s; });
  HeadingDriftTrackerOptions off;
  off.heading_drift_estimation = false;
  HeadingDriftTracker tracker(off);
  tracker.Update(g, 199);
  EXPECT_EQ(RateRadps(tracker), 0.0);
}

TEST(HeadingDriftTracker, FitsTheNodesWithinTheWindowBeforeTheLoopClosure) {
  const NodeGraph g = Straight(200, TurnsBack);
  HeadingDriftTrackerOptions recent;
  recent.heading_drift_window_s = 90.0;
  HeadingDriftTracker tracker(recent);
  tracker.Update(g, 199);
  EXPECT_NEAR(RateRadps(tracker), -2e-3, 5e-5);
}

TEST(HeadingDriftTracker, SamplesTheDecidedNodesUntilNoLoopClosureCanReachThem) {
  NodeGraph g = Straight(200, TurnsBack);
  g.decided_live = 100;
  HeadingDriftTracker tracker{HeadingDriftTrackerOptions{}};
  for (size_t k = 0; k < g.decided_live; ++k) {
    DecidedNode kept;
    kept.host_id = g.nodes[k].id;
    tracker.AddDecided(g.nodes[k], kept);
  }
  tracker.Update(g, 199);
  EXPECT_GT(RateRadps(tracker), -1.5e-3);  // both stretches
  tracker.ForgetBefore(400000000000);  // 300 s before it: the decided nodes
  tracker.Update(g, 199);
  EXPECT_NEAR(RateRadps(tracker), -2e-3, 5e-5);
}

TEST(HeadingDriftTracker, AppliesTheHeadingPerRadianTurnedTheLoopClosuresMeasured) {
  // Turning 0.3 rad a second one way and then the other, 20 s each, with a
  // gyro scale error of 1.5 % and no bias.
  NodeGraph g;
  double odom_yaw_rad = 0.0;
  for (int t = 0; t < 200; ++t) {
    Node node;
    node.id = t;
    node.stamp_ns = static_cast<int64_t>(t) * 1000000000;
    node.T_previous_node.yaw_rad = t == 0 ? 0.0 : ((t / 20) % 2 == 0 ? 0.3 : -0.3);
    odom_yaw_rad += node.T_previous_node.yaw_rad;
    node.T_odom_node.yaw_rad = NormalizeAngle(odom_yaw_rad);
    g.nodes.push_back(node);
    g.graph.AddNode({0.0, 0.0, NormalizeAngle(odom_yaw_rad + 0.015 * odom_yaw_rad)});
  }
  HeadingDriftTracker tracker{HeadingDriftTrackerOptions{}};
  tracker.Update(g, 199);
  EXPECT_NEAR(tracker.YawAdjustRad(0, 1.0), 0.015, 5e-4);
  EXPECT_NEAR(RateRadps(tracker), 0.0, 5e-5);
}

TEST(HeadingDriftTrackerOptions, TheDefaultsAreValid) { EXPECT_EQ(WhyInvalid(HeadingDriftTrackerOptions{}), "valid"); }

TEST(HeadingDriftTrackerOptions, RefusesAWindowThatIsNotPositive) {
  HeadingDriftTrackerOptions o;
  o.heading_drift_window_s = 0.0;
  EXPECT_EQ(WhyInvalid(o), "heading_drift_window_s must be positive, got 0");
}

TEST(HeadingDriftTrackerOptions, NamesARuleOfTheFitAsTheJsonDoes) {
  HeadingDriftTrackerOptions o;
  o.fit.min_span_s = -1.0;
  EXPECT_EQ(WhyInvalid(o), "heading_drift_min_span_s must not be negative, got -1");
}

}  // namespace
}  // namespace core
}  // namespace wb
