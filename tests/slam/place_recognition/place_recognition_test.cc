#include "slam/place_recognition/place_recognition.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

#include "tests/slam/why_invalid.h"

namespace wb {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// A one-frame template from (whisker, field) pairs.
SuperTemplate OneFrame(const std::vector<NormalisedReading>& readings) {
  SuperTemplateOptions options;
  options.window_frames = 1;
  SuperTemplateBuilder builder(options);
  builder.AddFrame(readings);
  return builder.Current();
}

TEST(ThresholdFromScores, TakesTheFamiliarMaximumAsThresholdAndRelatesTheGapToTheFamiliarSpread) {
  // Unscored, novel [2, 6), approach, familiar [7, 11), after.
  const std::vector<double> d = {kInf, kInf, 0.50, 0.42, 0.61, 0.47, 0.20, 0.10, 0.12, 0.08, 0.11, 0.30};
  const SpinThreshold t = ThresholdFromScores(d, 2, 6, 7, 11);
  EXPECT_DOUBLE_EQ(t.s_thresh, 0.12);      // eq. 4: max of 0.10 0.12 0.08 0.11
  EXPECT_DOUBLE_EQ(t.max_familiar, 0.12);  // eq. 6
  EXPECT_DOUBLE_EQ(t.min_familiar, 0.08);  // eq. 7
  EXPECT_DOUBLE_EQ(t.min_novel, 0.42);     // eq. 8: the approach (0.20) and after (0.30) stay out
  EXPECT_DOUBLE_EQ(t.confidence, (0.42 - 0.12) / (0.12 - 0.08));  // eq. 5: 7.5
  EXPECT_FALSE(t.failed);
}

TEST(ThresholdFromScores, FailsBelowConfidenceOneAndTakesTheLimitForAFamiliarRegionWithoutSpread) {
  // MinN 0.3, MaxF 0.2, MinF 0.05: C = 0.1 / 0.15 = 2/3.
  const SpinThreshold overlapping = ThresholdFromScores({0.3, 0.35, 0.2, 0.05}, 0, 2, 2, 4);
  EXPECT_DOUBLE_EQ(overlapping.confidence, 0.1 / 0.15);
  EXPECT_TRUE(overlapping.failed);

  const SpinThreshold flat = ThresholdFromScores({0.3, 0.35, 0.1, 0.1}, 0, 2, 2, 4);
  EXPECT_EQ(flat.confidence, kInf);
  EXPECT_FALSE(flat.failed);
  const SpinThreshold flat_and_no_gap = ThresholdFromScores({0.1, 0.35, 0.1, 0.1}, 0, 2, 2, 4);
  EXPECT_EQ(flat_and_no_gap.confidence, 0.0);
  EXPECT_TRUE(flat_and_no_gap.failed);

  const SpinThreshold no_scores = ThresholdFromScores({kInf, kInf, 0.1, 0.1}, 0, 2, 2, 4);
  EXPECT_TRUE(std::isnan(no_scores.confidence));
  EXPECT_TRUE(no_scores.failed);
}

TEST(DifferenceScore, IsTheMeanAbsoluteDifferenceOverTheSlotsValidInBoth) {
  // Whisker 0 in both, whisker 1 only in a, whisker 5 only in b: s = 3 slots.
  const SuperTemplate a = OneFrame({{0, {0.2f, 0.4f, 0.6f}}, {1, {0.9f, 0.9f, 0.9f}}});
  const SuperTemplate b = OneFrame({{0, {0.3f, 0.1f, 0.6f}}, {5, {0.0f, 0.0f, 0.0f}}});
  EXPECT_EQ(a.ValidSlots(), 6);
  EXPECT_NEAR(DifferenceScore(a, b), (0.1 + 0.3 + 0.0) / 3.0, 1e-7);
  EXPECT_NEAR(DifferenceScore(b, a), DifferenceScore(a, b), 0.0);
  EXPECT_EQ(DifferenceScore(a, a), 0.0);
}

TEST(DifferenceScore, IsInfiniteWithNothingInCommonAndRefusesDifferentWindows) {
  const SuperTemplate a = OneFrame({{0, {0.2f, 0.4f, 0.6f}}});
  const SuperTemplate b = OneFrame({{63, {0.2f, 0.4f, 0.6f}}});
  EXPECT_EQ(DifferenceScore(a, b), kInf);
  SuperTemplateBuilder five;  // default window: 5 frames
  five.AddFrame({{0, {0.2f, 0.4f, 0.6f}}});
  EXPECT_THROW(DifferenceScore(a, five.Current()), std::invalid_argument);
}

TEST(SuperTemplateBuilder, PlacesEachFrameInItsSlotsOldestFirstAndRefusesUnknownWhiskers) {
  SuperTemplateOptions options;
  options.window_frames = 2;
  SuperTemplateBuilder builder(options);
  builder.AddFrame({{3, {0.1f, 0.2f, 0.3f}}});
  EXPECT_EQ(builder.Current().ValidSlots(), 3);  // the frame before the first is invalid
  builder.AddFrame({{4, {0.7f, 0.8f, 0.9f}}});
  builder.AddFrame({{5, {0.4f, 0.5f, 0.6f}}});  // pushes out whisker 3's frame
  const SuperTemplate t = builder.Current();
  EXPECT_EQ(t.ValidSlots(), 6);
  EXPECT_EQ(t.value_01[4 * 3 + 1], 0.8f);                            // frame 0 (oldest), whisker 4, axis 1
  EXPECT_EQ(t.value_01[(kTemplateWhiskers + 5) * 3 + 2], 0.6f);      // frame 1, whisker 5, axis 2
  EXPECT_EQ(t.valid[3 * 3], 0);
  EXPECT_THROW(builder.AddFrame({{kTemplateWhiskers, {0.f, 0.f, 0.f}}}), std::invalid_argument);
}

TEST(TemplateMemory, NeverMatchesTheMostRecentMinGapTemplates) {
  TemplateMemoryOptions options;
  options.min_gap = 2;
  options.s_thresh = 0.05;
  TemplateMemory memory(options);
  const SuperTemplate query = OneFrame({{0, {0.5f, 0.5f, 0.5f}}});
  memory.Add(OneFrame({{0, {0.6f, 0.5f, 0.5f}}}));  // 0: d = 0.1 / 3
  memory.Add(OneFrame({{0, {0.9f, 0.5f, 0.5f}}}));  // 1: d = 0.4 / 3
  memory.Add(query);                                // 2 and 3: identical, but within the gap
  memory.Add(query);
  const TemplateMatch match = memory.Match(query);
  EXPECT_EQ(match.index, 0);
  EXPECT_NEAR(match.score, 0.1 / 3.0, 1e-7);
  EXPECT_TRUE(match.familiar);  // eq. 3: 0.033 <= 0.05

  TemplateMemory young(options);
  young.Add(query);
  young.Add(query);
  EXPECT_EQ(young.Match(query).index, -1);
  EXPECT_FALSE(young.Match(query).familiar);
}

// Seeded draws of our own (std distributions differ between standard libraries).
class Gaussian {
 public:
  explicit Gaussian(uint64_t seed) : rng_(seed) {}
  double operator()() {  // Box-Muller from two uniform (0, 1] draws
    const double u1 = (static_cast<double>(rng_() >> 11) + 1.0) * 0x1.0p-53;
    const double u2 = static_cast<double>(rng_() >> 11) * 0x1.0p-53;
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
  }
  double Uniform() { return static_cast<double>(rng_() >> 11) * 0x1.0p-53; }

 private:
  std::mt19937_64 rng_;
};

TEST(TemplateMemory, FindsTheSameBestMatchAsComparingWithEveryTemplate) {
  // Match gives up on a template as soon as it cannot beat the best so far;
  // the answer must be the one of comparing with all of them to the end.
  Gaussian random(99);
  const auto random_template = [&random] {
    SuperTemplateBuilder builder;  // 5 frames
    for (int frame = 0; frame < 5; ++frame) {
      std::vector<NormalisedReading> readings;
      for (int w = 0; w < kTemplateWhiskers; ++w) {
        if (random.Uniform() < 0.1) continue;  // excluded as faulty
        readings.push_back({w, {static_cast<float>(random.Uniform()), static_cast<float>(random.Uniform()),
                                static_cast<float>(random.Uniform())}});
      }
      builder.AddFrame(readings);
    }
    return builder.Current();
  };
  TemplateMemoryOptions options;
  options.min_gap = 3;
  TemplateMemory memory(options);
  for (int i = 0; i < 200; ++i) memory.Add(random_template());
  for (int q = 0; q < 5; ++q) {
    const SuperTemplate query = random_template();
    int best = -1;
    double best_score = kInf;
    for (int i = 0; i + options.min_gap < memory.size(); ++i) {
      const double d = DifferenceScore(query, memory.at(i));
      if (d < best_score) best = i, best_score = d;
    }
    const TemplateMatch match = memory.Match(query);
    EXPECT_EQ(match.index, best);
    EXPECT_EQ(match.score, best_score);
  }
}

// A spin at the `spin` track's 0.3 rad/s sampled at 100 Hz: every whisker
// axis a smooth periodic function of the heading plus seeded Gaussian noise;
// whisker 7 is excluded as faulty in every third frame.
struct Spin {
  std::vector<SuperTemplate> templates;
  std::vector<double> heading_rad;  // of each template's last frame
};

constexpr double kTurnRate_radps = 0.3;
constexpr double kFrame_s = 0.01;

// `burst_begin_rad`..`burst_end_rad` of heading: half the whiskers read 0.3
// higher (people walking past the field).
Spin MakeSpin(double total_rad, double noise_01, double burst_begin_rad = 0.0, double burst_end_rad = 0.0) {
  Gaussian gaussian(2024);
  std::vector<double> phase(kTemplateSlotsPerFrame), harmonic(kTemplateSlotsPerFrame);
  for (int k = 0; k < kTemplateSlotsPerFrame; ++k) {
    phase[static_cast<size_t>(k)] = 2.0 * M_PI * gaussian.Uniform();
    harmonic[static_cast<size_t>(k)] = 1.0 + static_cast<double>(k % 3);
  }
  Spin spin;
  SuperTemplateBuilder builder;
  const int frames = static_cast<int>(total_rad / (kTurnRate_radps * kFrame_s));
  for (int i = 0; i < frames; ++i) {
    const double heading_rad = kTurnRate_radps * kFrame_s * i;
    const bool burst = heading_rad >= burst_begin_rad && heading_rad < burst_end_rad;
    std::vector<NormalisedReading> readings;
    for (int w = 0; w < kTemplateWhiskers; ++w) {
      if (w == 7 && i % 3 == 0) continue;
      NormalisedReading r;
      r.whisker = w;
      for (int a = 0; a < kTemplateAxes; ++a) {
        const size_t k = static_cast<size_t>(w * kTemplateAxes + a);
        const double clean = 0.5 + 0.2 * std::sin(harmonic[k] * heading_rad + phase[k]);
        r.field_01[static_cast<size_t>(a)] =
            static_cast<float>(clean + noise_01 * gaussian() + (burst && w % 2 == 0 ? 0.3 : 0.0));
      }
      readings.push_back(r);
    }
    builder.AddFrame(readings);
    spin.templates.push_back(builder.Current());
    spin.heading_rad.push_back(heading_rad);
  }
  return spin;
}

constexpr double kDeg = M_PI / 180.0;
// Two turns and 20 deg: the robot does not stop on the dot.
constexpr double kSpinTotal_rad = 4.0 * M_PI + 20.0 * kDeg;

// Computed once for the tests that share it (a calibration takes seconds).
const Spin& CleanSpin() {
  static const Spin spin = MakeSpin(kSpinTotal_rad, 0.01);
  return spin;
}
const SpinCalibration& CleanCalibration() {
  static const SpinCalibration calibration = CalibrateFromSpins(CleanSpin().templates);
  return calibration;
}

TEST(CalibrateFromSpins, FindsTheEndOfEachTurnWithinTenDegreesFromTheScoresAlone) {
  const Spin& spin = CleanSpin();
  const SpinCalibration& c = CleanCalibration();
  ASSERT_GE(c.first_turn_end, 0) << c.reason;
  ASSERT_GE(c.second_turn_end, 0) << c.reason;
  EXPECT_NEAR(spin.heading_rad[static_cast<size_t>(c.first_turn_end)], 2.0 * M_PI, 10.0 * kDeg);
  EXPECT_NEAR(spin.heading_rad[static_cast<size_t>(c.second_turn_end)], 4.0 * M_PI, 10.0 * kDeg);
  EXPECT_EQ(c.novel_begin, SpinCalibrationOptions{}.min_gap + 1);
  EXPECT_EQ(c.novel_end, c.first_turn_end - (SpinCalibrationOptions{}.min_gap + 1));
  EXPECT_EQ(c.region[static_cast<size_t>(c.first_turn_end)], SpinRegion::kFamiliar);
  EXPECT_EQ(c.region[static_cast<size_t>(c.novel_end - 1)], SpinRegion::kNovel);
  EXPECT_EQ(c.region.back(), SpinRegion::kAfter);
}

TEST(CalibrateFromSpins, FiltersTheDetectionScoreAsEquationNineRestartingAtTheSecondTurn) {
  const SpinCalibration& c = CleanCalibration();
  ASSERT_GE(c.second_turn_end, 0) << c.reason;
  const double k1 = SpinCalibrationOptions{}.k1;
  const size_t gap = static_cast<size_t>(SpinCalibrationOptions{}.min_gap + 1);
  const size_t first = static_cast<size_t>(c.novel_begin), f1 = static_cast<size_t>(c.first_turn_end);
  EXPECT_TRUE(std::isnan(c.filtered_score[first - 1]));
  EXPECT_EQ(c.filtered_score[first], c.detection_score[first]);
  for (size_t j = first + 1; j < f1; ++j) {
    ASSERT_NEAR(c.filtered_score[j], k1 * c.filtered_score[j - 1] + (1.0 - k1) * c.detection_score[j], 1e-12) << j;
  }
  // The second turn's own memory is empty for min_gap + 1 templates: no r
  // yet, while D goes on over the whole memory; then r starts afresh.
  EXPECT_TRUE(std::isinf(c.detection_score[f1]));
  EXPECT_TRUE(std::isnan(c.filtered_score[f1]));
  EXPECT_TRUE(std::isfinite(c.min_score[f1]));
  EXPECT_EQ(c.filtered_score[f1 + gap], c.detection_score[f1 + gap]);
  for (size_t j = f1 + gap + 1; j < c.filtered_score.size(); ++j) {
    ASSERT_NEAR(c.filtered_score[j], k1 * c.filtered_score[j - 1] + (1.0 - k1) * c.detection_score[j], 1e-12) << j;
  }
}

TEST(CalibrateFromSpins, ACleanSpinGivesConfidenceAboveOneAndABurstInTheSecondTurnBelowOne) {
  const SpinCalibration& clean = CleanCalibration();
  EXPECT_FALSE(clean.failed) << clean.reason;
  EXPECT_GT(clean.threshold.confidence, 1.0);
  EXPECT_GT(clean.threshold.s_thresh, 0.0);
  EXPECT_LT(clean.threshold.s_thresh, clean.threshold.min_novel);

  // 2 s of disturbance half-way through the second turn.
  const SpinCalibration spoiled =
      CalibrateFromSpins(MakeSpin(kSpinTotal_rad, 0.01, 3.0 * M_PI, 3.0 * M_PI + 0.6).templates);
  ASSERT_GE(spoiled.second_turn_end, 0) << spoiled.reason;
  EXPECT_LT(spoiled.threshold.confidence, 1.0);
  EXPECT_TRUE(spoiled.failed);
  EXPECT_FALSE(spoiled.reason.empty());
}

TEST(CalibrateFromSpins, SaysWhyWhenTheRecordingHoldsNoFullTurn) {
  const SpinCalibration c = CalibrateFromSpins(MakeSpin(1.5 * M_PI, 0.01).templates);
  EXPECT_TRUE(c.failed);
  EXPECT_EQ(c.first_turn_end, -1);
  // The detector never fired (not: it fired and nothing fitted).
  EXPECT_EQ(c.reason.rfind("no end of the first turn", 0), 0u) << c.reason;
}

TEST(SuperTemplateOptions, TheDefaultsAreValid) { EXPECT_EQ(WhyInvalid(SuperTemplateOptions{}), "valid"); }

TEST(SuperTemplateOptions, RefusesATemplateOfNoFrames) {
  SuperTemplateOptions o;
  o.window_frames = 0;
  EXPECT_EQ(WhyInvalid(o), "window_frames must be at least 1, got 0");
  EXPECT_THROW(SuperTemplateBuilder builder(o), std::invalid_argument);
}

TEST(TemplateMemoryOptions, TheDefaultsAreValid) { EXPECT_EQ(WhyInvalid(TemplateMemoryOptions{}), "valid"); }

TEST(TemplateMemoryOptions, RefusesANegativeGap) {
  TemplateMemoryOptions o;
  o.min_gap = -1;
  EXPECT_EQ(WhyInvalid(o), "min_gap must be at least 0, got -1");
  EXPECT_THROW(TemplateMemory memory(o), std::invalid_argument);
}

TEST(TemplateMemoryOptions, RefusesAThresholdThatIsNotFinite) {
  TemplateMemoryOptions o;
  o.s_thresh = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(WhyInvalid(o), "s_thresh must be a finite number");
}

TEST(SpinCalibrationOptions, TheDefaultsAreValid) { EXPECT_EQ(WhyInvalid(SpinCalibrationOptions{}), "valid"); }

TEST(SpinCalibrationOptions, RefusesANegativeGap) {
  SpinCalibrationOptions o;
  o.min_gap = -1;
  EXPECT_EQ(WhyInvalid(o), "min_gap must be at least 0, got -1");
}

TEST(SpinCalibrationOptions, RefusesAFilterConstantOfOne) {
  SpinCalibrationOptions o;
  o.k1 = 1.0;
  EXPECT_EQ(WhyInvalid(o), "k1 must be at least 0 and below 1, got 1");
}

TEST(SpinCalibrationOptions, RefusesADescentFractionOfZero) {
  SpinCalibrationOptions o;
  o.descent_fraction = 0.0;
  EXPECT_EQ(WhyInvalid(o), "descent_fraction must be above 0 and below 1, got 0");
}

TEST(SpinCalibrationOptions, RefusesABandBelowTheFamiliarLevel) {
  SpinCalibrationOptions o;
  o.descent_fit_low = -0.1;
  EXPECT_EQ(WhyInvalid(o), "descent_fit_low must not be negative, got -0.1");
}

TEST(SpinCalibrationOptions, RefusesABandWhoseTopIsNotAboveItsBottom) {
  SpinCalibrationOptions o;
  o.descent_fit_high = 0.2;
  EXPECT_EQ(WhyInvalid(o), "descent_fit_high must be above descent_fit_low (0.2) and at most 1, got 0.2");
}

TEST(CalibrateFromSpins, RefusesOptionsThatAreNotValid) {
  SpinCalibrationOptions o;
  o.k1 = -0.5;
  try {
    CalibrateFromSpins({}, o);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "spin calibration: k1 must be at least 0 and below 1, got -0.5");
  }
}

}  // namespace
}  // namespace wb
