// The rules of AssociationOptions, ApeOptions and RpeOptions, each with its
// text, and the metrics that refuse options breaking one.

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "replay/metrics.h"

namespace wb {
namespace {

template <typename Options>
std::string WhyInvalid(const Options& options) {
  std::string why;
  EXPECT_FALSE(options.IsValid(&why));
  return why;
}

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

TEST(MetricsOptions, DefaultsAreValid) {
  std::string why;
  EXPECT_TRUE(AssociationOptions{}.IsValid(&why)) << why;
  EXPECT_TRUE(ApeOptions{}.IsValid(&why)) << why;
  EXPECT_TRUE(RpeOptions{}.IsValid(&why)) << why;
}

TEST(AssociationOptions, MaxTimeDifferenceMustBeFiniteAndNotNegative) {
  AssociationOptions options;
  options.max_time_difference_s = -0.1;
  EXPECT_EQ(WhyInvalid(options), "max_time_difference_s must be a finite number >= 0, got -0.1");
  options.max_time_difference_s = NAN;
  EXPECT_EQ(WhyInvalid(options), "max_time_difference_s must be a finite number >= 0, got nan");
}

TEST(AssociationOptions, EstimateTimeOffsetMustBeFinite) {
  AssociationOptions options;
  options.estimate_time_offset_s = INFINITY;
  EXPECT_EQ(WhyInvalid(options), "estimate_time_offset_s must be a finite number, got inf");
}

TEST(AssociationOptions, AssociateByStampRefusesInvalidOptions) {
  AssociationOptions options;
  options.max_time_difference_s = -1.0;
  try {
    AssociateByStamp(Line(3), Line(3), options);
    FAIL() << "invalid options were accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "AssociateByStamp: max_time_difference_s must be a finite number >= 0, got -1");
  }
}

TEST(ApeOptions, ScaleCorrectionNeedsAnAlignment) {
  ApeOptions options;
  options.correct_scale = true;
  EXPECT_EQ(WhyInvalid(options),
            "correct_scale needs alignment kSe3 or kSe2 (evo's scale-only mode is not offered), got alignment kNone");
  options.alignment = Alignment::kSe2;
  std::string why;
  EXPECT_TRUE(options.IsValid(&why)) << why;
}

TEST(ApeOptions, ComputeApeRefusesInvalidOptions) {
  ApeOptions options;
  options.correct_scale = true;
  try {
    ComputeApe(Line(3), Line(3), options);
    FAIL() << "invalid options were accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(),
                 "ComputeApe: correct_scale needs alignment kSe3 or kSe2 (evo's scale-only mode is not offered), "
                 "got alignment kNone");
  }
}

TEST(RpeOptions, DeltaMustBeAtLeastOneFrame) {
  RpeOptions options;
  options.delta_frames = 0;
  EXPECT_EQ(WhyInvalid(options), "delta_frames must be at least 1, got 0");
}

TEST(RpeOptions, ComputeRpeRefusesInvalidOptions) {
  RpeOptions options;
  options.delta_frames = -2;
  try {
    ComputeRpe(Line(3), Line(3), options);
    FAIL() << "invalid options were accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "ComputeRpe: delta_frames must be at least 1, got -2");
  }
}

}  // namespace
}  // namespace wb
