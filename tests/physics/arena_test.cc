#include "physics/arena.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>
#include <string>
#include <vector>
#include <stdexcept>

#include "physics/world.h"

namespace wb {
namespace {

// The axis-aligned box around an obstacle's footprint (exact for the lab's yaws, multiples of 90 degrees).
struct FootprintBox {
  double min_x_m, max_x_m, min_y_m, max_y_m;
};

FootprintBox Footprint(const Obstacle& o) {
  const Eigen::Vector3d size = ObstacleSize(o.kind);
  const double c = std::abs(std::cos(o.yaw_rad)), s = std::abs(std::sin(o.yaw_rad));
  const double half_x_m = (c * size.x() + s * size.y()) / 2, half_y_m = (s * size.x() + c * size.y()) / 2;
  return {o.x_m - half_x_m, o.x_m + half_x_m, o.y_m - half_y_m, o.y_m + half_y_m};
}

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

TEST(LabArena, ObstacleKindsHaveTheThesisLabDimensions) {
  // Thesis section 3.2.3: bricks, foam walls (one 1.04 m long), large blocks.
  EXPECT_EQ(ObstacleSize(ObstacleKind::kBrick25x12x6_5), Eigen::Vector3d(0.25, 0.12, 0.065));
  EXPECT_EQ(ObstacleSize(ObstacleKind::kFoamWall112x10x40), Eigen::Vector3d(1.12, 0.10, 0.40));
  EXPECT_EQ(ObstacleSize(ObstacleKind::kFoamWall104x10x40), Eigen::Vector3d(1.04, 0.10, 0.40));
  EXPECT_EQ(ObstacleSize(ObstacleKind::kBlock19_5x18_5x48_5), Eigen::Vector3d(0.195, 0.185, 0.485));
  EXPECT_EQ(ObstacleName(ObstacleKind::kFoamWall104x10x40), "foam_wall_1.04x0.1x0.4");
}

TEST(LabArena, HasTheThesisCountsOfWallsAndBlocksOnlyLabKindsAndTheSameField) {
  const ArenaLayout lab = LabArenaLayout();
  const ArenaLayout thesis = ThesisArenaLayout();
  EXPECT_EQ(lab.name, "lab");
  EXPECT_EQ(lab.min_x_m, thesis.min_x_m);
  EXPECT_EQ(lab.max_x_m, thesis.max_x_m);
  EXPECT_EQ(lab.min_y_m, thesis.min_y_m);
  EXPECT_EQ(lab.max_y_m, thesis.max_y_m);
  std::map<ObstacleKind, int> count;
  for (const Obstacle& o : lab.obstacles) ++count[o.kind];
  EXPECT_EQ(count.size(), 4u);  // no kind of the simulated arena
  EXPECT_EQ(count[ObstacleKind::kFoamWall112x10x40], 3);
  EXPECT_EQ(count[ObstacleKind::kFoamWall104x10x40], 1);
  EXPECT_EQ(count[ObstacleKind::kBlock19_5x18_5x48_5], 4);
  EXPECT_GT(count[ObstacleKind::kBrick25x12x6_5], 0);
}

TEST(LabArena, EveryObstacleLiesWhollyInsideTheFieldAndNoTwoOverlap) {
  const ArenaLayout layout = LabArenaLayout();
  for (size_t i = 0; i < layout.obstacles.size(); ++i) {
    const FootprintBox a = Footprint(layout.obstacles[i]);
    EXPECT_GE(a.min_x_m, layout.min_x_m) << i;
    EXPECT_LE(a.max_x_m, layout.max_x_m) << i;
    EXPECT_GE(a.min_y_m, layout.min_y_m) << i;
    EXPECT_LE(a.max_y_m, layout.max_y_m) << i;
    for (size_t k = i + 1; k < layout.obstacles.size(); ++k) {
      const FootprintBox b = Footprint(layout.obstacles[k]);
      const bool apart = a.max_x_m < b.min_x_m || b.max_x_m < a.min_x_m || a.max_y_m < b.min_y_m ||
                         b.max_y_m < a.min_y_m;
      EXPECT_TRUE(apart) << "obstacles " << i << " and " << k << " overlap";
    }
  }
}

TEST(Arena, ANameGivesItsLayoutAndAnUnknownNameIsRefusedWithTheNames) {
  EXPECT_EQ(ArenaNames(), (std::vector<std::string>{"thesis", "lab"}));
  EXPECT_EQ(ArenaLayoutNamed("thesis").obstacles.size(), ThesisArenaLayout().obstacles.size());
  EXPECT_EQ(ArenaLayoutNamed("lab").name, "lab");
  try {
    ArenaLayoutNamed("moon");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "unknown arena 'moon': expected one of thesis, lab");
  }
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
