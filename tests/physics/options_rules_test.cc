// The rules of WorldOptions::IsValid and FloorOptions::IsValid, one test each,
// and the entry points that check them.

#include <gtest/gtest.h>

#include <string>

#include "physics/arena.h"
#include "physics/world.h"
#include "tests/common/broken_rule.h"

namespace wb {
namespace {

INSTANTIATE_TEST_SUITE_P(
    WorldOptions, RuleTest,
    testing::Values(
        Broken<WorldOptions>("TimeStepMustBePositive", [](WorldOptions* o) { o->dt_s = 0.0; },
                             "dt_s must be positive, got 0"),
        Broken<WorldOptions>("SolverNeedsAnIteration", [](WorldOptions* o) { o->solver_iterations = 0; },
                             "solver_iterations must be at least 1, got 0"),
        Broken<WorldOptions>("GravityMustNotBeNegative", [](WorldOptions* o) { o->gravity_mps2 = -9.81; },
                             "gravity_mps2 must not be negative, got -9.81"),
        Broken<WorldOptions>("LinearSpeedLimitMustBePositive", [](WorldOptions* o) { o->max_linear_speed_mps = 0.0; },
                             "max_linear_speed_mps must be positive, got 0"),
        Broken<WorldOptions>("AngularSpeedLimitMustBePositive",
                             [](WorldOptions* o) { o->max_angular_speed_radps = -1.0; },
                             "max_angular_speed_radps must be positive, got -1")),
    RuleName);

INSTANTIATE_TEST_SUITE_P(
    FloorOptions, RuleTest,
    testing::Values(
        Broken<FloorOptions>("RoughnessMustNotBeNegative", [](FloorOptions* o) { o->roughness_stddev_m = -0.001; },
                             "roughness_stddev_m must not be negative, got -0.001"),
        Broken<FloorOptions>("CellSizeMustBePositive", [](FloorOptions* o) { o->cell_size_m = 0.0; },
                             "cell_size_m must be positive, got 0"),
        Broken<FloorOptions>("FrictionMustNotBeNegative", [](FloorOptions* o) { o->friction = -0.5; },
                             "friction must not be negative, got -0.5")),
    RuleName);

TEST(PhysicsOptions, DefaultsAndTheThesisFloorAreValid) {
  std::string why;
  EXPECT_TRUE(WorldOptions{}.IsValid(&why)) << why;
  EXPECT_TRUE(FloorOptions{}.IsValid(&why)) << why;
  EXPECT_TRUE(ThesisArenaLayout().floor.IsValid(nullptr));
}

TEST(PhysicsOptions, EntryPointsRejectInvalidOptionsWithTheRule) {
  WorldOptions options;
  options.dt_s = -0.001;
  EXPECT_EQ(InvalidArgumentOf([&] { World world(options); }), "World: dt_s must be positive, got -0.001");
  World world;
  ArenaLayout layout = ThesisArenaLayout();
  layout.floor.roughness_stddev_m = 0.002;
  layout.floor.cell_size_m = 0.0;
  EXPECT_EQ(InvalidArgumentOf([&] { BuildArena(world, layout, 1); }),
            "BuildArena: floor: cell_size_m must be positive, got 0");
}

}  // namespace
}  // namespace wb
