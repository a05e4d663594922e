#include "slam/core/scale_tracker.h"

#include <gtest/gtest.h>

#include "tests/slam/why_invalid.h"

namespace wb {
namespace core {
namespace {

// The robot drives straight along x, 2 mm per frame, over seven 0.3 m boxes
// 1.5 m apart, while the odometry counts 2 mm / true_per_odom_distance; the
// eight whiskers of one array, tips at forward coordinates -0.2625 + 0.075 k,
// touch while over a box.
void DriveOverBoxes(double true_per_odom_distance, ScaleTracker* tracker) {
  const double step_m = 0.002;
  for (int i = 0; i < 6000; ++i) {
    const double x_m = step_m * i;
    std::vector<TipObservation> contacts;
    for (int k = 0; k < 8; ++k) {
      const double tip_forward_m = -0.2625 + 0.075 * k;
      for (int box = 0; box < 7; ++box) {
        const double start_m = 1.0 + 1.5 * box;
        if (x_m + tip_forward_m >= start_m && x_m + tip_forward_m <= start_m + 0.3) {
          contacts.push_back({k, {tip_forward_m, 0.0, 0.1}});
        }
      }
    }
    const double odom_step_m = i == 0 ? 0.0 : step_m / true_per_odom_distance;
    tracker->AddFrame({odom_step_m, 0.0, 0.0}, {x_m / true_per_odom_distance, 0.0, 0.0}, contacts);
  }
}

TEST(ScaleTracker, EstimatesTheTrueDistancePerOdometryDistanceFromTheEdgesPassingTheWhiskers) {
  ScaleTracker tracker{ScaleTrackerOptions{}};
  DriveOverBoxes(1.05, &tracker);
  EXPECT_NEAR(tracker.current(), 1.05, 0.005);
  EXPECT_EQ(tracker.live(), 1.0);  // until the live graph adopts it
}

TEST(ScaleTracker, TheLiveGraphAdoptsAChangeOfTheRefreshSizeOnce) {
  ScaleTracker tracker{ScaleTrackerOptions{}};
  DriveOverBoxes(1.05, &tracker);
  EXPECT_TRUE(tracker.Refresh());
  EXPECT_EQ(tracker.live(), tracker.current());
  EXPECT_FALSE(tracker.Refresh());
}

TEST(ScaleTracker, TheLiveGraphKeepsItsScaleThroughASmallerChange) {
  ScaleTrackerOptions coarse;
  coarse.scale_refresh_change = 0.1;
  ScaleTracker tracker(coarse);
  DriveOverBoxes(1.05, &tracker);
  EXPECT_FALSE(tracker.Refresh());
  EXPECT_EQ(tracker.live(), 1.0);
}

TEST(ScaleTracker, WithTheEstimationOffTheScaleIsOne) {
  ScaleTrackerOptions off;
  off.scale_estimation = false;
  ScaleTracker tracker(off);
  DriveOverBoxes(1.05, &tracker);
  EXPECT_EQ(tracker.current(), 1.0);
  EXPECT_FALSE(tracker.Refresh());
}

TEST(ScaleTrackerOptions, TheDefaultsAreValid) { EXPECT_EQ(WhyInvalid(ScaleTrackerOptions{}), "valid"); }

TEST(ScaleTrackerOptions, RefusesANegativeRefreshChange) {
  ScaleTrackerOptions o;
  o.scale_refresh_change = -0.002;
  EXPECT_EQ(WhyInvalid(o), "scale_refresh_change must not be negative, got -0.002");
}

TEST(ScaleTrackerOptions, NamesARuleOfTheEstimatorAsTheJsonDoes) {
  ScaleTrackerOptions o;
  o.estimator.min_groups = 0;
  EXPECT_EQ(WhyInvalid(o), "scale_min_groups must be at least 1, got 0");
}

}  // namespace
}  // namespace core
}  // namespace wb
