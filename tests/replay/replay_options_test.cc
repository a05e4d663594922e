// The rules of ReplayOptions, each with its text, and RunReplay refusing
// options that break one before it opens anything.

#include "replay/replay_options.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "replay/replay_run.h"

namespace wb {
namespace {

std::string WhyInvalid(const ReplayOptions& options) {
  std::string why;
  EXPECT_FALSE(options.IsValid(&why));
  return why;
}

TEST(ReplayOptions, DefaultsAreValid) {
  std::string why;
  EXPECT_TRUE(ReplayOptions{}.IsValid(&why)) << why;
}

TEST(ReplayOptions, MapVoxelSizeMustBePositiveAndFinite) {
  ReplayOptions options;
  options.map_voxel_size_m = 0.0;
  EXPECT_EQ(WhyInvalid(options), "map_voxel_size_m must be a positive finite number, got 0");
  options.map_voxel_size_m = -0.5;
  EXPECT_EQ(WhyInvalid(options), "map_voxel_size_m must be a positive finite number, got -0.5");
  options.map_voxel_size_m = INFINITY;
  EXPECT_EQ(WhyInvalid(options), "map_voxel_size_m must be a positive finite number, got inf");
}

TEST(ReplayOptions, ZeroingNeedsAtLeastOneFrame) {
  ReplayOptions options;
  options.zeroing_frames = 0;
  EXPECT_EQ(WhyInvalid(options), "zeroing_frames must be at least 1, got 0");
}

TEST(ReplayOptions, EstimatorParametersMustBeAJsonObject) {
  ReplayOptions options;
  options.estimator_parameters = nlohmann::json::array({1, 2});
  EXPECT_EQ(WhyInvalid(options), "estimator_parameters must be a JSON object, got [1,2]");
}

TEST(ReplayOptions, RunReplayRefusesInvalidOptionsBeforeOpeningTheDataset) {
  ReplayOptions options;
  options.zeroing_frames = -3;
  try {
    RunReplay("/nonexistent/never.mcap", options, ::testing::TempDir() + "/replay_invalid_options");
    FAIL() << "invalid options were accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "replay: zeroing_frames must be at least 1, got -3");
  }
}

}  // namespace
}  // namespace wb
