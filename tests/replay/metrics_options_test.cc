// The rules of AssociationOptions, ApeOptions and RpeOptions, each with its
// text, and the metrics that refuse options breaking one.

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "replay/metrics.h"
#include "tests/common/broken_rule.h"

namespace wb {
namespace {

Trajectory Line(int poses) {
  Trajectory t;
  for (int k = 0; k < poses; ++k) {
    StampedPose p;
    p.stamp_s = k;
    p.T_world_robot.translation().x() = 0.5 * k;
    t.push_back(p);
  }
  return t;
}

TEST(MetricsOptions, DefaultsAndAnAlignedScaleCorrectionAreValid) {
  std::string why;
  EXPECT_TRUE(AssociationOptions{}.IsValid(&why)) << why;
  EXPECT_TRUE(ApeOptions{}.IsValid(&why)) << why;
  EXPECT_TRUE(RpeOptions{}.IsValid(&why)) << why;
  ApeOptions scaled;
  scaled.correct_scale = true;
  scaled.alignment = Alignment::kSe2;
  EXPECT_TRUE(scaled.IsValid(&why)) << why;
}

INSTANTIATE_TEST_SUITE_P(
    AssociationOptions, RuleTest,
    testing::Values(
        Broken<AssociationOptions>("MaxTimeDifferenceMustNotBeNegative",
                                   [](AssociationOptions* o) { o->max_time_difference_s = -0.1; },
                                   "max_time_difference_s must be a finite number >= 0, got -0.1"),
        Broken<AssociationOptions>("MaxTimeDifferenceMustBeFinite",
                                   [](AssociationOptions* o) { o->max_time_difference_s = NAN; },
                                   "max_time_difference_s must be a finite number >= 0, got nan"),
        Broken<AssociationOptions>("EstimateTimeOffsetMustBeFinite",
                                   [](AssociationOptions* o) { o->estimate_time_offset_s = INFINITY; },
                                   "estimate_time_offset_s must be a finite number, got inf")),
    RuleName);

INSTANTIATE_TEST_SUITE_P(
    ApeOptions, RuleTest,
    testing::Values(Broken<ApeOptions>("ScaleCorrectionNeedsAnAlignment", [](ApeOptions* o) { o->correct_scale = true; },
                                       "correct_scale needs alignment kSe3 or kSe2 (evo's scale-only mode is not "
                                       "offered), got alignment kNone")),
    RuleName);

INSTANTIATE_TEST_SUITE_P(RpeOptions, RuleTest,
                         testing::Values(Broken<RpeOptions>("DeltaMustBeAtLeastOneFrame",
                                                            [](RpeOptions* o) { o->delta_frames = 0; },
                                                            "delta_frames must be at least 1, got 0")),
                         RuleName);

TEST(MetricsOptions, TheMetricsRefuseInvalidOptionsWithTheRule) {
  AssociationOptions association;
  association.max_time_difference_s = -1.0;
  EXPECT_EQ(InvalidArgumentOf([&] { AssociateByStamp(Line(3), Line(3), association); }),
            "AssociateByStamp: max_time_difference_s must be a finite number >= 0, got -1");
  ApeOptions ape;
  ape.correct_scale = true;
  EXPECT_EQ(InvalidArgumentOf([&] { ComputeApe(Line(3), Line(3), ape); }),
            "ComputeApe: correct_scale needs alignment kSe3 or kSe2 (evo's scale-only mode is not offered), "
            "got alignment kNone");
  RpeOptions rpe;
  rpe.delta_frames = -2;
  EXPECT_EQ(InvalidArgumentOf([&] { ComputeRpe(Line(3), Line(3), rpe); }),
            "ComputeRpe: delta_frames must be at least 1, got -2");
}

}  // namespace
}  // namespace wb
