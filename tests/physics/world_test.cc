#include "physics/world.h"

#include <gtest/gtest.h>

#include <memory>

#include "physics/arena.h"

namespace wb {
namespace {

// Drops a tumbling box onto the thesis arena and returns its final transform.
btTransform DropBox(int ticks) {
  World world;
  BuildArena(world, ThesisArenaLayout(), 1);
  auto* shape = world.AdoptShape(std::make_unique<btBoxShape>(btVector3(0.1, 0.05, 0.02)));
  btRigidBody* box = world.AddBody("falling_box", shape, 1.0,
                                   btTransform(btQuaternion(btVector3(1, 1, 0).normalized(), 0.4), btVector3(1.2, 0.05, 0.5)),
                                   kGroupRobot, kGroupEnvironment);
  box->setAngularVelocity(btVector3(1, 2, 3));
  for (int i = 0; i < ticks; ++i) world.Step();
  return box->getWorldTransform();
}

TEST(World, FreshWorldsRepeatBitForBit) {
  const btTransform a = DropBox(1500), b = DropBox(1500);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(a.getOrigin()[i], b.getOrigin()[i]);
  EXPECT_EQ(a.getRotation().w(), b.getRotation().w());
  EXPECT_EQ(a.getRotation().x(), b.getRotation().x());
}

TEST(World, BoxComesToRestOnTheObstacleItFellOn) {
  const btTransform T = DropBox(3000);
  // Box 1 of the layout (0.2 x 0.2 x 0.08) stands at (1.2, 0): the falling box lies on it.
  EXPECT_NEAR(T.getOrigin().z(), 0.08 + 0.02, 0.03);
}

TEST(World, TickCounterAndTimeAdvanceByTheFixedStep) {
  WorldOptions options;
  options.dt_s = 0.002;
  World world(options);
  for (int i = 0; i < 5; ++i) world.Step();
  EXPECT_EQ(world.tick(), 5);
  EXPECT_DOUBLE_EQ(world.time_s(), 0.01);
}

TEST(World, NonFiniteBodyStopsTheRunNamingTickAndBody) {
  World world;
  auto* shape = world.AdoptShape(std::make_unique<btSphereShape>(0.1));
  btRigidBody* ball = world.AddBody("test_ball", shape, 1.0, btTransform::getIdentity(), kGroupRobot, 0);
  world.Step();
  ball->setLinearVelocity(btVector3(std::nan(""), 0, 0));
  try {
    world.Step();
    FAIL() << "expected PhysicsDivergedError";
  } catch (const PhysicsDivergedError& e) {
    EXPECT_NE(std::string(e.what()).find("tick 2"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("test_ball"), std::string::npos) << e.what();
  }
}

TEST(World, ExplodingBodyStopsTheRun) {
  World world;
  auto* shape = world.AdoptShape(std::make_unique<btSphereShape>(0.1));
  btRigidBody* ball = world.AddBody("fast_ball", shape, 1.0, btTransform::getIdentity(), kGroupRobot, 0);
  ball->setLinearVelocity(btVector3(1000, 0, 0));
  EXPECT_THROW(world.Step(), PhysicsDivergedError);
}

}  // namespace
}  // namespace wb
