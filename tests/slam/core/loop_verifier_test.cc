#include "slam/core/loop_verifier.h"

#include <gtest/gtest.h>

#include "tests/slam/internal/brick_cloud.h"
#include "tests/slam/why_invalid.h"

namespace wb {
namespace core {
namespace {

using internal::BrickCloud;
using internal::Cloud;
using internal::Moved;

const Se2 kTruth{0.08, -0.05, 0.06};  // the scan's pose in the target's frame

// A second pass over the brick, the odometry's guess off the truth by kTruth.
Cloud ScanOfTheBrick() { return Moved(BrickCloud(2), kTruth.inverse()); }

// Identical boxes every 0.4 m along x, and a scan of the one at x = 0.
Cloud RowOfBoxes() {
  Cloud row;
  for (int k = -2; k <= 2; ++k) {
    for (const Eigen::Vector3d& p : Moved(BrickCloud(1 + k + 2, false), {0.4 * k, 0.0, 0.0})) row.push_back(p);
  }
  return row;
}

TEST(LoopVerifier, AcceptsAScanThatFitsOnePlaceAndGivesItsPose) {
  const std::optional<Se2> fit = LoopVerifier(VerificationOptions{}).Verify(BrickCloud(1), ScanOfTheBrick(), Se2{});
  ASSERT_TRUE(fit);
  EXPECT_NEAR(fit->x_m, kTruth.x_m, 0.005);
  EXPECT_NEAR(fit->y_m, kTruth.y_m, 0.005);
  EXPECT_NEAR(fit->yaw_rad, kTruth.yaw_rad, 0.01);
}

TEST(LoopVerifier, RefusesAFitThatCorrectsTheGuessByMoreThanIsPlausible) {
  VerificationOptions o;
  o.max_correction_m = 0.05;  // the truth is 0.094 m from the guess
  EXPECT_FALSE(LoopVerifier(o).Verify(BrickCloud(1), ScanOfTheBrick(), Se2{}));
}

TEST(LoopVerifier, RefusesAScanOfWhichTooFewTipsFit) {
  Cloud scan = ScanOfTheBrick();
  // A second brick, not in the target.
  for (const Eigen::Vector3d& p : Moved(BrickCloud(3, false), {0.0, -0.8, 0.0})) scan.push_back(p);
  EXPECT_FALSE(LoopVerifier(VerificationOptions{}).Verify(BrickCloud(1), scan, Se2{}));
}

TEST(LoopVerifier, RefusesAScanOnARepeatedPatternUnlessTheAmbiguityTestIsOff) {
  const Cloud scan = Moved(BrickCloud(9, false), {0.02, 0.01, 0.0});
  EXPECT_FALSE(LoopVerifier(VerificationOptions{}).Verify(RowOfBoxes(), scan, Se2{}));
  VerificationOptions without;
  without.ambiguity_restarts = 0;
  EXPECT_TRUE(LoopVerifier(without).Verify(RowOfBoxes(), scan, Se2{}));
}

TEST(VerificationOptions, TheDefaultsAreValid) { EXPECT_EQ(WhyInvalid(VerificationOptions{}), "valid"); }

TEST(VerificationOptions, RefusesACoarseCorrespondenceThatIsNotPositive) {
  VerificationOptions o;
  o.icp_coarse_correspondence_m = 0.0;
  EXPECT_EQ(WhyInvalid(o), "icp_coarse_correspondence_m must be positive, got 0");
}

TEST(VerificationOptions, RefusesAFineCorrespondenceBeyondTheCoarseOne) {
  VerificationOptions o;
  o.icp_fine_correspondence_m = 0.5;
  EXPECT_EQ(WhyInvalid(o),
            "icp_fine_correspondence_m must be positive and at most icp_coarse_correspondence_m (0.4), got 0.5");
}

TEST(VerificationOptions, RefusesNoIcpIterations) {
  VerificationOptions o;
  o.icp_max_iterations = 0;
  EXPECT_EQ(WhyInvalid(o), "icp_max_iterations must be at least 1, got 0");
}

TEST(VerificationOptions, RefusesAnInlierDistanceThatIsNotPositive) {
  VerificationOptions o;
  o.inlier_distance_m = -0.02;
  EXPECT_EQ(WhyInvalid(o), "inlier_distance_m must be positive, got -0.02");
}

TEST(VerificationOptions, RefusesAnInlierRatioAboveOne) {
  VerificationOptions o;
  o.min_inlier_ratio = 1.5;
  EXPECT_EQ(WhyInvalid(o), "min_inlier_ratio must be between 0 and 1, got 1.5");
}

TEST(VerificationOptions, RefusesAnInlierRmseThatIsNotPositive) {
  VerificationOptions o;
  o.max_inlier_rmse_m = 0.0;
  EXPECT_EQ(WhyInvalid(o), "max_inlier_rmse_m must be positive, got 0");
}

TEST(VerificationOptions, RefusesAMaximumCorrectionThatIsNotPositive) {
  VerificationOptions o;
  o.max_correction_m = 0.0;
  EXPECT_EQ(WhyInvalid(o), "max_correction_m must be positive, got 0");
}

TEST(VerificationOptions, RefusesAMaximumHeadingCorrectionThatIsNotPositive) {
  VerificationOptions o;
  o.max_correction_rad = 0.0;
  EXPECT_EQ(WhyInvalid(o), "max_correction_rad must be positive, got 0");
}

TEST(VerificationOptions, RefusesANegativeNumberOfRestarts) {
  VerificationOptions o;
  o.ambiguity_restarts = -1;
  EXPECT_EQ(WhyInvalid(o), "ambiguity_restarts must be at least 0, got -1");
}

TEST(VerificationOptions, RefusesANegativeAmbiguityTolerance) {
  VerificationOptions o;
  o.ambiguity_tolerance_m = -0.05;
  EXPECT_EQ(WhyInvalid(o), "ambiguity_tolerance_m must not be negative, got -0.05");
}

TEST(VerificationOptions, RefusesANegativeAmbiguityHeadingTolerance) {
  VerificationOptions o;
  o.ambiguity_tolerance_rad = -0.03;
  EXPECT_EQ(WhyInvalid(o), "ambiguity_tolerance_rad must not be negative, got -0.03");
}

TEST(VerificationOptions, RefusesAnAmbiguityInlierFractionAboveOne) {
  VerificationOptions o;
  o.ambiguity_inlier_fraction = 2.0;
  EXPECT_EQ(WhyInvalid(o), "ambiguity_inlier_fraction must be between 0 and 1, got 2");
}

}  // namespace
}  // namespace core
}  // namespace wb
