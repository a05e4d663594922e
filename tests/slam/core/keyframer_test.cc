#include "slam/core/keyframer.h"

#include <gtest/gtest.h>

#include "tests/slam/why_invalid.h"

namespace wb {
namespace core {
namespace {

Eigen::Isometry3d AtX(double x_m) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation().x() = x_m;
  return T;
}

TEST(Keyframer, MakesANodeEveryQuarterMetreOfTravel) {
  Keyframer keyframer{KeyframerOptions{}};
  keyframer.Advance(Se2{});
  keyframer.Advance({0.125, 0.0, 0.0});
  EXPECT_FALSE(keyframer.NodeDue(0.0, Se2{}, {0.125, 0.0, 0.0}));
  keyframer.Advance({0.25, 0.0, 0.0});
  EXPECT_DOUBLE_EQ(keyframer.travel_m(), 0.25);
  EXPECT_TRUE(keyframer.NodeDue(0.0, Se2{}, {0.25, 0.0, 0.0}));
  EXPECT_FALSE(keyframer.NodeDue(0.125, Se2{0.125, 0.0, 0.0}, {0.25, 0.0, 0.0}));
}

TEST(Keyframer, CountsThePathTravelledNotTheDisplacement) {
  Keyframer keyframer{KeyframerOptions{}};
  keyframer.Advance(Se2{});
  keyframer.Advance({0.125, 0.0, 0.0});
  keyframer.Advance(Se2{});
  EXPECT_DOUBLE_EQ(keyframer.travel_m(), 0.25);
  EXPECT_TRUE(keyframer.NodeDue(0.0, Se2{}, Se2{}));
}

TEST(Keyframer, MakesANodeWhenTurningOnTheSpot) {
  Keyframer keyframer{KeyframerOptions{}};
  keyframer.Advance(Se2{});
  EXPECT_FALSE(keyframer.NodeDue(0.0, Se2{}, {0.0, 0.0, -0.1}));
  EXPECT_TRUE(keyframer.NodeDue(0.0, Se2{}, {0.0, 0.0, -0.2}));
}

TEST(Keyframer, KeepsTheFirstTipPerCentimetreVoxelInTheNodesFrame) {
  Keyframer keyframer{KeyframerOptions{}};
  // The node at x = 1 m, the robot 0.5 m on; the second tip lies 2 mm from the first.
  keyframer.AddContacts(AtX(1.0), AtX(1.5), 1.0, {{0, {0.105, 0.005, 0.1}}, {1, {0.107, 0.005, 0.1}}});
  const std::vector<Eigen::Vector3d> tips = keyframer.NodeTips();
  ASSERT_EQ(tips.size(), 1u);
  EXPECT_NEAR(tips[0].x(), 0.605, 1e-12);
}

TEST(Keyframer, ScalesTheOdometryMotionFromTheNode) {
  Keyframer keyframer{KeyframerOptions{}};
  keyframer.AddContacts(AtX(1.0), AtX(1.5), 1.1, {{0, {0.105, 0.005, 0.1}}});
  ASSERT_EQ(keyframer.NodeTips().size(), 1u);
  EXPECT_NEAR(keyframer.NodeTips()[0].x(), 0.655, 1e-12);
}

TEST(Keyframer, ANewNodeStartsWithoutTips) {
  Keyframer keyframer{KeyframerOptions{}};
  keyframer.AddContacts(AtX(0.0), AtX(0.0), 1.0, {{0, {0.1, 0.0, 0.1}}});
  keyframer.StartNode();
  EXPECT_TRUE(keyframer.NodeTips().empty());
}

TEST(KeyframerOptions, TheDefaultsAreValid) { EXPECT_EQ(WhyInvalid(KeyframerOptions{}), "valid"); }

TEST(KeyframerOptions, RefusesAKeyframeDistanceThatIsNotPositive) {
  KeyframerOptions o;
  o.keyframe_distance_m = -1.0;
  EXPECT_EQ(WhyInvalid(o), "keyframe_distance_m must be positive, got -1");
}

TEST(KeyframerOptions, RefusesAKeyframeRotationThatIsNotPositive) {
  KeyframerOptions o;
  o.keyframe_rotation_rad = 0.0;
  EXPECT_EQ(WhyInvalid(o), "keyframe_rotation_rad must be positive, got 0");
}

TEST(KeyframerOptions, RefusesANodeVoxelThatIsNotPositive) {
  KeyframerOptions o;
  o.node_voxel_m = 0.0;
  EXPECT_EQ(WhyInvalid(o), "node_voxel_m must be positive, got 0");
}

}  // namespace
}  // namespace core
}  // namespace wb
