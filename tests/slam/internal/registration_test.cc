#include "slam/internal/registration.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "tests/slam/internal/brick_cloud.h"
#include "tests/slam/why_invalid.h"

namespace wb {
namespace internal {
namespace {

TEST(ScanMatcher2d, RegistrationRecoversAKnownOffsetOnASyntheticBrickCloud) {
  const Cloud target = BrickCloud(1);
  const Se2 T_target_source{0.08, -0.05, 0.06};
  const Cloud source = Moved(BrickCloud(2), T_target_source.inverse());
  ScanMatcher2d matcher(target);
  const Icp2dResult fit = matcher.Align(source, Se2{}, Icp2dOptions{});
  EXPECT_TRUE(fit.converged);
  EXPECT_NEAR(fit.T_target_source.x_m, T_target_source.x_m, 0.005);
  EXPECT_NEAR(fit.T_target_source.y_m, T_target_source.y_m, 0.005);
  EXPECT_NEAR(fit.T_target_source.yaw_rad, T_target_source.yaw_rad, 0.01);
  EXPECT_GT(fit.inlier_ratio, 0.95);
  EXPECT_LT(fit.inlier_rmse_m, 0.01);
}

TEST(ScanMatcher2d, APoorStartEndsWithALowInlierRatioNotAFalseFit) {
  const Cloud target = BrickCloud(1);
  ScanMatcher2d matcher(target);
  // Only the wall, started 1 m off: nothing in reach but part of the wall.
  Cloud wall;
  for (const Eigen::Vector3d& p : target) {
    if (p.z() > 0.12) wall.push_back(p);
  }
  const Icp2dResult fit = matcher.Align(Moved(wall, Se2{0.0, -1.0, 0.0}), Se2{}, Icp2dOptions{});
  EXPECT_LT(fit.inlier_ratio, 0.5);
}

TEST(KdTreeSearch, ScoreCountsThePointsWithinTheInlierDistance) {
  const Cloud target = {{0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}};
  ScanMatcher2d matcher(target);
  double ratio = 0.0, rmse_m = 0.0;
  matcher.Score({{0.01, 0.0, 0.0}, {1.0, 0.5, 0.0}}, Se2{}, 0.02, &ratio, &rmse_m);
  EXPECT_DOUBLE_EQ(ratio, 0.5);
  EXPECT_NEAR(rmse_m, 0.01, 1e-6);
}

TEST(VoxelDownsample, KeepsOneCentroidPerOccupiedVoxel) {
  const Cloud points = {{0.01, 0.01, 0.01}, {0.03, 0.03, 0.03}, {0.51, 0.01, 0.01}};
  const Cloud filtered = VoxelDownsample(points, 0.1);
  ASSERT_EQ(filtered.size(), 2u);
}

TEST(Icp2dOptions, TheDefaultsAreValid) { EXPECT_EQ(WhyInvalid(Icp2dOptions{}), "valid"); }

TEST(Icp2dOptions, RefusesNoPasses) {
  Icp2dOptions o;
  o.max_correspondence_m.clear();
  EXPECT_EQ(WhyInvalid(o), "max_correspondence_m must hold a distance per pass");
}

TEST(Icp2dOptions, RefusesACorrespondenceDistanceThatIsNotPositive) {
  Icp2dOptions o;
  o.max_correspondence_m = {0.4, 0.0};
  EXPECT_EQ(WhyInvalid(o), "max_correspondence_m must be positive, got 0");
}

TEST(Icp2dOptions, RefusesNoIterations) {
  Icp2dOptions o;
  o.max_iterations = 0;
  EXPECT_EQ(WhyInvalid(o), "max_iterations must be at least 1, got 0");
}

TEST(Icp2dOptions, RefusesATransformationEpsilonThatIsNotPositive) {
  Icp2dOptions o;
  o.transformation_epsilon = 0.0;
  EXPECT_EQ(WhyInvalid(o), "transformation_epsilon must be positive, got 0");
}

TEST(Icp2dOptions, RefusesARotationEpsilonThatIsNotPositive) {
  Icp2dOptions o;
  o.rotation_epsilon_rad = -1e-4;
  EXPECT_EQ(WhyInvalid(o), "rotation_epsilon_rad must be positive, got -0.0001");
}

TEST(Icp2dOptions, RefusesAnInlierDistanceThatIsNotPositive) {
  Icp2dOptions o;
  o.inlier_distance_m = 0.0;
  EXPECT_EQ(WhyInvalid(o), "inlier_distance_m must be positive, got 0");
}

TEST(ScanMatcher2d, RefusesOptionsThatAreNotValid) {
  ScanMatcher2d matcher(BrickCloud(1));
  Icp2dOptions o;
  o.max_iterations = 0;
  try {
    matcher.Align(BrickCloud(2), Se2{}, o);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "ICP: max_iterations must be at least 1, got 0");
  }
}

TEST(GicpOptions, TheDefaultsAreValid) { EXPECT_EQ(WhyInvalid(GicpOptions{}), "valid"); }

TEST(GicpOptions, RefusesACorrespondenceDistanceThatIsNotPositive) {
  GicpOptions o;
  o.max_correspondence_m = 0.0;
  EXPECT_EQ(WhyInvalid(o), "max_correspondence_m must be positive, got 0");
}

TEST(GicpOptions, RefusesNoNeighboursPerCovariance) {
  GicpOptions o;
  o.correspondence_randomness = 0;
  EXPECT_EQ(WhyInvalid(o), "correspondence_randomness must be at least 1, got 0");
}

TEST(GicpOptions, RefusesNoIterations) {
  GicpOptions o;
  o.max_iterations = 0;
  EXPECT_EQ(WhyInvalid(o), "max_iterations must be at least 1, got 0");
}

TEST(GicpOptions, RefusesATransformationEpsilonThatIsNotPositive) {
  GicpOptions o;
  o.transformation_epsilon = 0.0;
  EXPECT_EQ(WhyInvalid(o), "transformation_epsilon must be positive, got 0");
}

TEST(GicpMatcher, RefusesOptionsThatAreNotValid) {
  GicpOptions o;
  o.max_iterations = 0;
  try {
    GicpMatcher matcher(o);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "GICP: max_iterations must be at least 1, got 0");
  }
}

}  // namespace
}  // namespace internal
}  // namespace wb
