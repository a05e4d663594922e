#include "physics/arena.h"

#include <gtest/gtest.h>

#include <set>

namespace wb {
namespace {

TEST(Arena, ObstacleKindsHaveTheThesisDimensions) {
  // Thesis section 3.2.1, items 1-6.
  EXPECT_EQ(ObstacleSize(ObstacleKind::kBox20x20x8), Eigen::Vector3d(0.2, 0.2, 0.08));
  EXPECT_EQ(ObstacleSize(ObstacleKind::kBox40x20x10), Eigen::Vector3d(0.4, 0.2, 0.1));
  EXPECT_EQ(ObstacleSize(ObstacleKind::kBox30x20x10), Eigen::Vector3d(0.3, 0.2, 0.1));
  EXPECT_EQ(ObstacleSize(ObstacleKind::kBox30x40x8), Eigen::Vector3d(0.3, 0.4, 0.08));
  EXPECT_EQ(ObstacleSize(ObstacleKind::kWall40x8x30), Eigen::Vector3d(0.4, 0.08, 0.3));
  EXPECT_EQ(ObstacleSize(ObstacleKind::kWall15x20x40), Eigen::Vector3d(0.15, 0.2, 0.4));
}

TEST(Arena, FieldIsElevenPointEightBySevenPointTwoMetresAndHoldsEveryObstacle) {
  const ArenaLayout layout = ThesisArenaLayout();
  EXPECT_NEAR(layout.max_x_m - layout.min_x_m, 11.8, 1e-9);
  EXPECT_NEAR(layout.max_y_m - layout.min_y_m, 7.2, 1e-9);
  for (const Obstacle& o : layout.obstacles) {
    EXPECT_GT(o.x_m, layout.min_x_m);
    EXPECT_LT(o.x_m, layout.max_x_m);
    EXPECT_GT(o.y_m, layout.min_y_m);
    EXPECT_LT(o.y_m, layout.max_y_m);
  }
}

TEST(Arena, UsesAllSixObstacleKinds) {
  std::set<ObstacleKind> kinds;
  for (const Obstacle& o : ThesisArenaLayout().obstacles) kinds.insert(o.kind);
  EXPECT_EQ(kinds.size(), 6u);
}

}  // namespace
}  // namespace wb
