#include "slam/internal/heading_drift.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "tests/slam/why_invalid.h"

namespace wb {
namespace internal {
namespace {

// A robot that turns one way and then the other (as the eight and the random
// track do) at 0.3 rad/s, sampled every second; the heading correction is
// what a gyro with this bias rate and scale error leaves, with +-5 mrad of
// deterministic scatter (the loop closures' precision).
std::vector<HeadingDriftSample> Samples(double rate_radps, double per_turn, int seconds) {
  std::vector<HeadingDriftSample> samples;
  double turned_rad = 0.0;
  for (int t = 0; t <= seconds; ++t) {
    if (t > 0) turned_rad += (t / 20) % 2 == 0 ? 0.3 : -0.3;
    const double scatter_rad = 0.005 * std::sin(1.7 * t);
    samples.push_back({100.0 + t, turned_rad, 0.2 + rate_radps * t + per_turn * turned_rad + scatter_rad});
  }
  return samples;
}

TEST(HeadingDrift, RecoversTheBiasRateAndTheScaleErrorOfTheGyro) {
  const HeadingDrift drift = FitHeadingDrift(Samples(-1.5e-3, 0.015, 300), HeadingDriftOptions{});
  ASSERT_TRUE(drift.fitted);
  EXPECT_NEAR(drift.rate_radps, -1.5e-3, 5e-5);
  EXPECT_NEAR(drift.per_turn, 0.015, 5e-4);
}

TEST(HeadingDrift, WithoutTurningTheScaleStaysAtItsPriorAndTheRateTakesTheDrift) {
  std::vector<HeadingDriftSample> samples = Samples(2e-3, 0.0, 300);
  for (HeadingDriftSample& s : samples) s.turned_rad = 0.0;
  const HeadingDrift drift = FitHeadingDrift(samples, HeadingDriftOptions{});
  ASSERT_TRUE(drift.fitted);
  EXPECT_NEAR(drift.rate_radps, 2e-3, 5e-5);
  EXPECT_NEAR(drift.per_turn, 0.0, 1e-9);
}

TEST(HeadingDrift, ASpanShorterThanTheMinimumIsNotFitted) {
  HeadingDriftOptions options;
  options.min_span_s = 60.0;
  const HeadingDrift drift = FitHeadingDrift(Samples(1e-3, 0.01, 59), options);
  EXPECT_FALSE(drift.fitted);
  EXPECT_EQ(drift.rate_radps, 0.0);
  EXPECT_EQ(drift.per_turn, 0.0);
}

TEST(HeadingDriftOptions, TheDefaultsAreValid) { EXPECT_EQ(WhyInvalid(HeadingDriftOptions{}), "valid"); }

TEST(HeadingDriftOptions, RefusesANegativeSpan) {
  HeadingDriftOptions options;
  options.min_span_s = -1.0;
  EXPECT_EQ(WhyInvalid(options), "min_span_s must not be negative, got -1");
  EXPECT_THROW(FitHeadingDrift(Samples(1e-3, 0.01, 100), options), std::invalid_argument);
}

}  // namespace
}  // namespace internal
}  // namespace wb
