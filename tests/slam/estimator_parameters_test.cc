#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "slam/estimator.h"

namespace wb {
namespace {

TEST(MakeEstimator, BuildsCoreAndThesis) {
  EXPECT_EQ(MakeEstimator("core", 0.01)->name(), "core");
  EXPECT_EQ(MakeEstimator("thesis", 0.01)->name(), "thesis");
}

TEST(MakeEstimator, AnOverrideReplacesTheParameterAndShowsInParameters) {
  const auto core = MakeEstimator("core", 0.01, {{"loop_search_radius_m", 0.7}});
  EXPECT_DOUBLE_EQ(core->Parameters().at("loop_search_radius_m").get<double>(), 0.7);
  const auto thesis = MakeEstimator("thesis", 0.01, {{"distance_loop_closure_m", 2.0}, {"use_odom", false}});
  EXPECT_DOUBLE_EQ(thesis->Parameters().at("distance_loop_closure_m").get<double>(), 2.0);
  EXPECT_FALSE(thesis->Parameters().at("use_odom").get<bool>());
}

TEST(MakeEstimator, AnUnknownOverrideNamesTheKeyAndTheEstimator) {
  for (const std::string name : {"core", "thesis"}) {
    try {
      MakeEstimator(name, 0.01, {{"no_such_key", 1.0}});
      FAIL() << "expected std::invalid_argument for " << name;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("no_such_key"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("'" + name + "'"), std::string::npos) << e.what();
    }
  }
}

TEST(MakeEstimator, AnOverrideOfTheWrongTypeIsRefused) {
  EXPECT_THROW(MakeEstimator("core", 0.01, {{"scan_min_points", 2.5}}), std::invalid_argument);
  EXPECT_THROW(MakeEstimator("thesis", 0.01, {{"use_odom", 1}}), std::invalid_argument);
}

}  // namespace
}  // namespace wb
