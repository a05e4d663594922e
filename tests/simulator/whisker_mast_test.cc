#include "simulator/whisker_mast.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "physics/arena.h"

namespace wb {
namespace {

// A fixed base (static body) carrying one mast that hangs along world -z.
struct MastRig {
  explicit MastRig(double gravity_mps2, MastOptions options = {}) : world(MakeWorldOptions(gravity_mps2)) {
    auto* base_shape = world.AdoptShape(std::make_unique<btBoxShape>(btVector3(0.05, 0.05, 0.05)));
    base = world.AddBody("base", base_shape, 0.0, btTransform(btQuaternion::getIdentity(), btVector3(0, 0, 1.0)),
                         kGroupRobot, 0);
    const btTransform T_base_whisker(btQuaternion(btVector3(1, 0, 0), M_PI), btVector3(0, 0, -0.06));
    mast = std::make_unique<WhiskerMast>(world, base, T_base_whisker, WhiskerMount{}, options, 0);
    mast->SetActive(world, true);
  }
  static WorldOptions MakeWorldOptions(double gravity_mps2) {
    WorldOptions o;
    o.gravity_mps2 = gravity_mps2;
    return o;
  }
  // Pushes the tip with `force_N`, always perpendicular to the mast, in the
  // plane of the whisker z axis and the direction `direction_rad` from whisker
  // x towards y, so the lever arm is the full mast length.
  void StepWithTipForce(double force_N, double direction_rad = 0.0) {
    const btTransform T_world_pivot = base->getWorldTransform() *
                                      btTransform(btQuaternion(btVector3(1, 0, 0), M_PI), btVector3(0, 0, -0.06));
    const Eigen::Vector3d u = mast->MastDirWhisker();
    const btVector3 u_world = T_world_pivot.getBasis() * btVector3(u.x(), u.y(), u.z());
    const btVector3 d_world = T_world_pivot.getBasis() * btVector3(std::cos(direction_rad), std::sin(direction_rad), 0);
    const btVector3 push = (d_world - d_world.dot(u_world) * u_world).normalized() * force_N;
    const btVector3 tip = T_world_pivot.getOrigin() + 0.15 * u_world;
    mast->body()->applyForce(push, tip - mast->body()->getCenterOfMassPosition());
    world.Step();
  }
  World world;
  btRigidBody* base = nullptr;
  std::unique_ptr<WhiskerMast> mast;
};

TEST(WhiskerMast, TipForceSettlesWithinFivePercentOfTheStaticAngle) {
  MastRig rig(0.0);
  const double force_N = 1.0;
  for (int i = 0; i < 3000; ++i) rig.StepWithTipForce(force_N);
  // Rotation about whisker y tilts the tip towards +x: theta = F L / k.
  const double expected_rad = force_N * 0.15 / rig.mast->stiffness_Nm_per_rad();
  const double angle_rad = std::acos(rig.mast->MastDirWhisker().z());
  EXPECT_NEAR(angle_rad, expected_rad, 0.05 * expected_rad);
  EXPECT_GT(rig.mast->MastDirWhisker().x(), 0.0);
}

// The mast's direction once a fresh rig has pushed its tip for 3 s with the
// force that would bend it 0.8 rad (as on a box top) about the hinge.
Eigen::Vector3d MastDirBentTowards(const MastOptions& options, double direction_rad) {
  const double force_N = 0.8 * options.stiffness_Nm_per_rad / 0.15;
  MastRig rig(0.0, options);
  for (int i = 0; i < 3000; ++i) rig.StepWithTipForce(force_N, direction_rad);
  return rig.mast->MastDirWhisker();
}

// A silicone hinge bends alike in every direction: theta = F L / k along a
// joint axis and between the two, and towards the push.
TEST(WhiskerMast, AnAxisymmetricHingeBendsAsFarInEveryDirectionAndTowardsThePush) {
  MastOptions options;
  options.axisymmetric_hinge = true;
  for (const double direction_rad : {0.0, M_PI / 4, 3 * M_PI / 4, -M_PI / 3}) {
    const Eigen::Vector3d u = MastDirBentTowards(options, direction_rad);
    EXPECT_NEAR(std::acos(u.z()), 0.8, 0.002) << "direction " << direction_rad;
    EXPECT_NEAR(std::atan2(u.y(), u.x()), direction_rad, 0.002) << "direction " << direction_rad;
  }
}

// The what-if (simulate --per-axis-hinge): Spring2's springs on the two joint
// angles agree with the axisymmetric hinge along a joint axis only, and bend
// the mast less and off the push on the diagonal.
TEST(WhiskerMast, PerAxisHingeSpringsBendTheMastLessAndOffThePushOnTheDiagonal) {
  MastOptions options;
  options.axisymmetric_hinge = false;
  const Eigen::Vector3d along_axis = MastDirBentTowards(options, 0.0);
  EXPECT_NEAR(std::acos(along_axis.z()), 0.8, 0.002);
  const Eigen::Vector3d diagonal = MastDirBentTowards(options, M_PI / 4);
  EXPECT_NEAR(std::acos(diagonal.z()), 0.760, 0.005);
  EXPECT_GT(std::abs(std::atan2(diagonal.y(), diagonal.x()) - M_PI / 4), 0.03);  // about 3 deg off
}

TEST(WhiskerMast, ReleasedMastReturnsToRest) {
  MastRig rig(0.0);
  for (int i = 0; i < 1000; ++i) rig.StepWithTipForce(1.0);
  ASSERT_GT(std::acos(rig.mast->MastDirWhisker().z()), 0.1);
  for (int i = 0; i < 1000; ++i) rig.world.Step();  // one second, critically damped at 9 Hz
  EXPECT_LT(std::acos(std::min(1.0, rig.mast->MastDirWhisker().z())), 1e-3);
  EXPECT_TRUE(rig.mast->IsSettled());
}

TEST(WhiskerMast, RestingMastSagsToTheClosedFormEquilibrium) {
  // A mast pointing sideways (pivot axis tilted 90 deg) sags under gravity by
  // m g L/2 / k; the resting pose must agree with the simulated one.
  MastOptions options;
  WorldOptions world_options;
  World world(world_options);
  auto* base_shape = world.AdoptShape(std::make_unique<btBoxShape>(btVector3(0.05, 0.05, 0.05)));
  btRigidBody* base = world.AddBody("base", base_shape, 0.0, btTransform(btQuaternion::getIdentity(), btVector3(0, 0, 1)),
                                    kGroupRobot, 0);
  const btTransform T_base_whisker(btQuaternion(btVector3(1, 0, 0), M_PI / 2), btVector3(0, 0, 0));
  WhiskerMast mast(world, base, T_base_whisker, WhiskerMount{}, options, 0);
  const Eigen::Vector2d resting = mast.DeflectionRad();
  EXPECT_NEAR(resting.norm(), options.mass_kg * 9.81 * 0.075 / options.stiffness_Nm_per_rad, 2e-3);
  mast.SetActive(world, true);
  for (int i = 0; i < 2000; ++i) world.Step();
  EXPECT_NEAR((mast.DeflectionRad() - resting).norm(), 0.0, 2e-4);
}

// A mast on a fixed base, its rest direction 45 deg off straight down.
struct TiltedMastRig {
  TiltedMastRig() {
    auto* base_shape = world.AdoptShape(std::make_unique<btBoxShape>(btVector3(0.05, 0.05, 0.05)));
    base = world.AddBody("base", base_shape, 0.0, btTransform(btQuaternion::getIdentity(), btVector3(0, 0, 1)),
                         kGroupRobot, 0);
    mast = std::make_unique<WhiskerMast>(world, base, T_base_whisker, WhiskerMount{}, MastOptions{}, 0);
    mast->SetActive(world, true);
  }
  // Angle between the mast and world -z.
  double AngleFromDownRad() const {
    const Eigen::Vector3d u = mast->MastDirWhisker();
    const btVector3 u_world = T_base_whisker.getBasis() * btVector3(u.x(), u.y(), u.z());
    return std::acos(std::clamp(-u_world.z(), -1.0, 1.0));
  }
  World world;
  const btTransform T_base_whisker{btQuaternion(btVector3(1, 0, 0), 0.75 * M_PI), btVector3(0, 0, 0)};
  btRigidBody* base = nullptr;
  std::unique_ptr<WhiskerMast> mast;
};

TEST(WhiskerMast, ABrokenMastLosesItsSpringAndHangsStraightDown) {
  TiltedMastRig rig;
  for (int i = 0; i < 1000; ++i) rig.world.Step();
  ASSERT_NEAR(rig.AngleFromDownRad(), M_PI / 4, 0.04);  // the spring holds it (gravity sag 0.02 rad)
  rig.mast->Break(rig.world);
  EXPECT_TRUE(rig.mast->faulty());
  EXPECT_EQ(rig.mast->stiffness_Nm_per_rad(), 0.0);
  for (int i = 0; i < 8000; ++i) rig.world.Step();  // a lightly damped 1.6 Hz pendulum settles
  EXPECT_LT(rig.AngleFromDownRad(), 0.03);
  EXPECT_FALSE(rig.mast->IsSettled());  // a faulty mast is always solved
}

TEST(WhiskerMast, AStuckMastHoldsAgainstSmallTorquesAndStaysWhereAPushLeavesIt) {
  MastRig rig(9.81);
  rig.mast->Seize(rig.world);
  const MastOptions options;
  const double elastic_rad = options.stuck_breakaway_torque_Nm / options.stuck_stiffness_Nm_per_rad;
  auto angle_rad = [&] { return std::acos(std::min(1.0, rig.mast->MastDirWhisker().z())); };
  auto step = [&](double force_N) {
    rig.mast->SlideSeizedAnchor();
    rig.StepWithTipForce(force_N);
  };
  for (int i = 0; i < 2000; ++i) step(1.0);  // 0.15 N m, half the breakaway torque: only the elastic give
  EXPECT_NEAR(angle_rad(), 0.15 / options.stuck_stiffness_Nm_per_rad, 0.005);
  for (int i = 0; i < 300; ++i) step(5.0);  // 0.75 N m turns it
  const double pushed_rad = angle_rad();
  ASSERT_GT(pushed_rad, 0.3);
  // A healthy mast springs back within a second (ReleasedMastReturnsToRest);
  // a stuck one gives back only the elastic part.
  for (int i = 0; i < 1000; ++i) step(0.0);
  EXPECT_NEAR(angle_rad(), pushed_rad - elastic_rad, 0.01);
  for (int i = 0; i < 5000; ++i) step(0.0);
  EXPECT_NEAR(angle_rad(), pushed_rad - elastic_rad, 0.01);  // no creep
}

TEST(WhiskerMast, SpringBeyondBulletsStableLimitIsRefused) {
  MastOptions options;
  options.stiffness_Nm_per_rad = 100.0;  // Bullet would silently clamp it [bullet3: Spring2 setStiffness]
  EXPECT_THROW(MastRig(0.0, options), std::invalid_argument);
}

TEST(WhiskerMast, WakesUpWhenAnObstacleComesWithinReach) {
  World world;
  BuildArena(world, ThesisArenaLayout(), 1);
  auto* base_shape = world.AdoptShape(std::make_unique<btBoxShape>(btVector3(0.05, 0.05, 0.05)));
  // Pivot 0.19 m above the floor, above box 1 of the layout at (1.2, 0) (0.08 m tall).
  btRigidBody* base = world.AddBody("base", base_shape, 0.0,
                                    btTransform(btQuaternion::getIdentity(), btVector3(0.6, 0, 0.25)), kGroupRobot, 0);
  const btTransform T_base_whisker(btQuaternion(btVector3(1, 0, 0), M_PI), btVector3(0, 0, -0.06));
  WhiskerMast mast(world, base, T_base_whisker, WhiskerMount{}, MastOptions{}, 0);
  EXPECT_FALSE(mast.CouldTouch(world.bullet()));  // bare floor, tip 4 cm above it
  base->setWorldTransform(btTransform(btQuaternion::getIdentity(), btVector3(1.2, 0, 0.25)));
  EXPECT_TRUE(mast.CouldTouch(world.bullet()));  // over the box
}

}  // namespace
}  // namespace wb
