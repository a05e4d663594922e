#include "slam/internal/odometry_scale.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "tests/slam/why_invalid.h"

namespace wb {
namespace internal {
namespace {

// The estimator itself is tested through the core's scale tracker (tests/slam/core/scale_tracker_test.cc).

TEST(OdometryScaleOptions, TheDefaultsAreValid) { EXPECT_EQ(WhyInvalid(OdometryScaleOptions{}), "valid"); }

TEST(OdometryScaleOptions, RefusesANegativeNumberOfFreeFrames) {
  OdometryScaleOptions o;
  o.min_free_frames = -1;
  EXPECT_EQ(WhyInvalid(o), "min_free_frames must be at least 0, got -1");
}

TEST(OdometryScaleOptions, RefusesAnEdgeMeasuredByOneWhisker) {
  OdometryScaleOptions o;
  o.group_min_whiskers = 1;
  EXPECT_EQ(WhyInvalid(o), "group_min_whiskers must be at least 2, got 1");
}

TEST(OdometryScaleOptions, RefusesANegativeResidual) {
  OdometryScaleOptions o;
  o.group_max_rms_m = -0.01;
  EXPECT_EQ(WhyInvalid(o), "group_max_rms_m must not be negative, got -0.01");
}

TEST(OdometryScaleOptions, RefusesAnEstimateFromNoEdges) {
  OdometryScaleOptions o;
  o.min_groups = 0;
  EXPECT_EQ(WhyInvalid(o), "min_groups must be at least 1, got 0");
}

TEST(OdometryScaleEstimator, RefusesOptionsThatAreNotValid) {
  OdometryScaleOptions o;
  o.min_groups = 0;
  EXPECT_THROW(OdometryScaleEstimator estimator(o), std::invalid_argument);
}

}  // namespace
}  // namespace internal
}  // namespace wb
