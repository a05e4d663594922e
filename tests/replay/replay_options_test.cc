// The rules of ReplayOptions, each with its text, and RunReplay refusing
// options that break one before it opens anything.

#include "replay/replay_options.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "replay/replay_run.h"
#include "tests/common/broken_rule.h"

namespace wb {
namespace {

TEST(ReplayOptions, DefaultsAreValid) {
  std::string why;
  EXPECT_TRUE(ReplayOptions{}.IsValid(&why)) << why;
}

INSTANTIATE_TEST_SUITE_P(
    ReplayOptions, RuleTest,
    testing::Values(
        Broken<ReplayOptions>("MapVoxelSizeMustNotBeZero", [](ReplayOptions* o) { o->map_voxel_size_m = 0.0; },
                              "map_voxel_size_m must be a positive finite number, got 0"),
        Broken<ReplayOptions>("MapVoxelSizeMustBePositive", [](ReplayOptions* o) { o->map_voxel_size_m = -0.5; },
                              "map_voxel_size_m must be a positive finite number, got -0.5"),
        Broken<ReplayOptions>("MapVoxelSizeMustBeFinite", [](ReplayOptions* o) { o->map_voxel_size_m = INFINITY; },
                              "map_voxel_size_m must be a positive finite number, got inf"),
        Broken<ReplayOptions>("ZeroingNeedsAtLeastOneFrame", [](ReplayOptions* o) { o->zeroing_frames = 0; },
                              "zeroing_frames must be at least 1, got 0"),
        Broken<ReplayOptions>("EstimatorParametersMustBeAJsonObject",
                              [](ReplayOptions* o) { o->estimator_parameters = nlohmann::json::array({1, 2}); },
                              "estimator_parameters must be a JSON object, got [1,2]")),
    RuleName);

TEST(ReplayOptions, RunReplayRefusesInvalidOptionsBeforeOpeningTheDataset) {
  ReplayOptions options;
  options.zeroing_frames = -3;
  EXPECT_EQ(InvalidArgumentOf([&] {
              RunReplay("/nonexistent/never.mcap", options, ::testing::TempDir() + "/replay_invalid_options");
            }),
            "replay: zeroing_frames must be at least 1, got -3");
}

}  // namespace
}  // namespace wb
