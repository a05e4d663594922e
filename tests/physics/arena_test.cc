#include "physics/arena.h"

#include <gtest/gtest.h>

#include <set>
#include <stdexcept>

#include "physics/world.h"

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

TEST(Arena, AMovingObstacleFollowsItsPathAndOnlyTheWhiskersFeelIt) {
  World world;
  ArenaLayout layout;  // bare floor
  MovingObstacle intruder;
  intruder.kind = ObstacleKind::kBox20x20x8;
  intruder.path = {{1.0, 0.0, 0.0}, {3.0, 2.0, 0.0}};
  layout.moving_obstacles = {intruder};
  const ArenaBodies bodies = BuildArena(world, layout, 1);
  ASSERT_EQ(bodies.moving.size(), 1u);
  auto x_at = [&](double t_s) {
    MoveObstacles(layout, bodies, t_s);
    world.Step();
    return bodies.moving[0]->getWorldTransform().getOrigin().x();
  };
  EXPECT_NEAR(x_at(0.5), 0.0, 1e-9);  // held at the first waypoint
  EXPECT_NEAR(x_at(2.0), 1.0, 1e-9);
  EXPECT_NEAR(x_at(9.0), 2.0, 1e-9);  // and at the last
  EXPECT_NEAR(bodies.moving[0]->getWorldTransform().getOrigin().z(), 0.04, 1e-9);

  // A downward ray 5 cm above its top: a whisker's sees it, a screw support ray does not.
  const btVector3 from(2.0, 0.0, 0.13), to(2.0, 0.0, -0.01);
  for (const int group : {int{kGroupWhisker}, int{kGroupRobot}}) {
    btCollisionWorld::ClosestRayResultCallback ray(from, to);
    ray.m_collisionFilterGroup = group;
    ray.m_collisionFilterMask = kGroupEnvironment;
    world.bullet().rayTest(from, to, ray);
    ASSERT_TRUE(ray.hasHit());
    EXPECT_NEAR(ray.m_hitPointWorld.z(), group == kGroupWhisker ? 0.08 : 0.0, 1e-6) << "group " << group;
  }
}

TEST(Arena, AMovingObstacleWhosePathGoesBackInTimeIsRejected) {
  World world;
  ArenaLayout layout;
  MovingObstacle intruder;
  intruder.path = {{2.0, 0.0, 0.0}, {1.0, 1.0, 0.0}};
  layout.moving_obstacles = {intruder};
  EXPECT_THROW(BuildArena(world, layout, 1), std::invalid_argument);
}

}  // namespace
}  // namespace wb
