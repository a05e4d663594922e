#include "slam/internal/registration.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

namespace wb {
namespace internal {
namespace {

// What whiskers leave on a brick: tips scattered over the top of a
// 0.3 x 0.2 m box 0.1 m high and along its four edges, and a strip of a wall
// face 0.6 m to its side; 'seed' picks the sample (a fixed LCG: the source and
// the target are different samples of the same brick, as on two passes).
Cloud BrickCloud(uint32_t seed) {
  uint32_t state = seed;
  auto uniform = [&state](double lo, double hi) {
    state = state * 1664525u + 1013904223u;
    return lo + (hi - lo) * (state >> 8) / static_cast<double>(1u << 24);
  };
  Cloud points;
  for (int i = 0; i < 200; ++i) points.emplace_back(uniform(-0.15, 0.15), uniform(-0.1, 0.1), 0.1);
  for (int i = 0; i < 40; ++i) {
    points.emplace_back(uniform(-0.15, 0.15), -0.1, 0.1);
    points.emplace_back(uniform(-0.15, 0.15), 0.1, 0.1);
    points.emplace_back(-0.15, uniform(-0.1, 0.1), 0.1);
    points.emplace_back(0.15, uniform(-0.1, 0.1), 0.1);
  }
  for (int i = 0; i < 60; ++i) points.emplace_back(uniform(-0.2, 0.2), 0.6, uniform(0.12, 0.18));
  return points;
}

Cloud Moved(const Cloud& points, const Se2& T) {
  Cloud out;
  for (const Eigen::Vector3d& p : points) out.push_back(T * p);
  return out;
}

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

}  // namespace
}  // namespace internal
}  // namespace wb
