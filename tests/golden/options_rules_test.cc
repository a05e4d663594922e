// The rules of ImageCompareOptions, SnapshotOptions, ChartOptions,
// CurveChartOptions and StripChartOptions, one test each, and the entry points
// that check them.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "golden/chart.h"
#include "golden/curve_chart.h"
#include "golden/image_compare.h"
#include "golden/snapshot.h"
#include "golden/strip_chart.h"
#include "tests/common/broken_rule.h"

namespace wb {
namespace {

INSTANTIATE_TEST_SUITE_P(
    ImageCompareOptions, RuleTest,
    testing::Values(
        Broken<ImageCompareOptions>("ChannelToleranceMustBeAChannelValue", [](ImageCompareOptions* o) { o->channel_tolerance = 256; },
                                    "channel_tolerance must be in [0, 255], got 256"),
        Broken<ImageCompareOptions>("PixelBudgetMustNotBeNegative", [](ImageCompareOptions* o) { o->max_differing_pixels = -1; },
                                    "max_differing_pixels must not be negative, got -1")),
    RuleName);

// The rules of a figure's size, which SnapshotOptions and the charts' options
// share, then the struct's own `rules`.
template <class Options>
std::vector<BrokenRule> FigureSizeRulesAnd(std::vector<BrokenRule> rules) {
  std::vector<BrokenRule> all = {
      Broken<Options>("WidthMustBeAtLeastOnePixel", [](Options* o) { o->width_px = 0; },
                      "width_px must be in [1, 8192], got 0"),
      Broken<Options>("WidthMustFitTheRenderer", [](Options* o) { o->width_px = 8193; },
                      "width_px must be in [1, 8192], got 8193"),
      Broken<Options>("HeightMustBeInRange", [](Options* o) { o->height_px = -1; },
                      "height_px must be in [1, 8192], got -1"),
      Broken<Options>("MarginMustNotBeNegative", [](Options* o) { o->margin_px = -1; },
                      "margin_px must not be negative, got -1"),
      Broken<Options>("TextScaleMustBeInRange", [](Options* o) { o->text_scale = 9; },
                      "text_scale must be in [1, 8], got 9")};
  all.insert(all.end(), rules.begin(), rules.end());
  return all;
}

INSTANTIATE_TEST_SUITE_P(
    SnapshotOptions, RuleTest,
    testing::ValuesIn(FigureSizeRulesAnd<SnapshotOptions>({
        Broken<SnapshotOptions>("PointSizeMustBePositive", [](SnapshotOptions* o) { o->point_size = 0.0; },
                                "point_size must be positive and finite, got 0"),
        Broken<SnapshotOptions>("PathWidthMustBeFinite", [](SnapshotOptions* o) { o->path_width_px = INFINITY; },
                                "path_width_px must be positive and finite, got inf")})),
    RuleName);

INSTANTIATE_TEST_SUITE_P(
    ChartOptions, RuleTest,
    testing::ValuesIn(FigureSizeRulesAnd<ChartOptions>({
        Broken<ChartOptions>("LineWidthMustBePositive", [](ChartOptions* o) { o->line_width_px = -2.5; },
                             "line_width_px must be positive and finite, got -2.5"),
        Broken<ChartOptions>("MarkerSizeMustBePositive", [](ChartOptions* o) { o->marker_size_px = 0.0; },
                             "marker_size_px must be positive and finite, got 0")})),
    RuleName);

INSTANTIATE_TEST_SUITE_P(
    CurveChartOptions, RuleTest,
    testing::ValuesIn(FigureSizeRulesAnd<CurveChartOptions>({
        Broken<CurveChartOptions>("XStartMustBeFinite", [](CurveChartOptions* o) { o->x_start = NAN; },
                                  "x_start must be finite, got nan"),
        Broken<CurveChartOptions>("XStepMustBePositive", [](CurveChartOptions* o) { o->x_step = 0.0; },
                                  "x_step must be positive and finite, got 0"),
        Broken<CurveChartOptions>("HorizontalLinesMustNotBeNegative", [](CurveChartOptions* o) { o->horizontal_lines = {{"threshold", -1.0, {}}}; },
                                  "horizontal line 'threshold' must be at a finite value >= 0, got -1"),
        Broken<CurveChartOptions>("VerticalLinesMustBeFinite", [](CurveChartOptions* o) { o->vertical_lines = {{"turn end", INFINITY, {}}}; },
                                  "vertical line 'turn end' must be at a finite value, got inf"),
        Broken<CurveChartOptions>("BandsMustGoLeftToRight", [](CurveChartOptions* o) { o->bands = {{"novel turn", 3.0, 2.0, {}}}; },
                                  "band 'novel turn' needs finite x0 < x1, got 3 and 2"),
        Broken<CurveChartOptions>("LineWidthMustBePositive", [](CurveChartOptions* o) { o->line_width_px = 0.0; },
                                  "line_width_px must be positive and finite, got 0"),
        Broken<CurveChartOptions>("ReferenceLineWidthMustBeInRange", [](CurveChartOptions* o) { o->reference_line_width_px = 17; },
                                  "reference_line_width_px must be in [1, 16], got 17")})),
    RuleName);

INSTANTIATE_TEST_SUITE_P(
    StripChartOptions, RuleTest,
    testing::ValuesIn(FigureSizeRulesAnd<StripChartOptions>({
        Broken<StripChartOptions>("ZeroLineWidthMustBeInRange", [](StripChartOptions* o) { o->zero_line_width_px = 0; },
                                  "zero_line_width_px must be in [1, 16], got 0"),
        Broken<StripChartOptions>("DotDiameterMustBePositive", [](StripChartOptions* o) { o->dot_diameter_px = -1.0; },
                                  "dot_diameter_px must be positive and finite, got -1"),
        Broken<StripChartOptions>("DotSpacingMustBeFinite", [](StripChartOptions* o) { o->dot_spacing_px = NAN; },
                                  "dot_spacing_px must be positive and finite, got nan"),
        Broken<StripChartOptions>("SummaryLineWidthMustBeInRange", [](StripChartOptions* o) { o->summary_line_width_px = 17; },
                                  "summary_line_width_px must be in [1, 16], got 17")})),
    RuleName);

TEST(GoldenOptions, DefaultsAndTheGoldenChecksComparisonAreValid) {
  std::string why;
  EXPECT_TRUE(ImageCompareOptions{}.IsValid(&why)) << why;
  EXPECT_TRUE(SnapshotOptions{}.IsValid(&why)) << why;
  EXPECT_TRUE(ChartOptions{}.IsValid(&why)) << why;
  EXPECT_TRUE(CurveChartOptions{}.IsValid(&why)) << why;
  EXPECT_TRUE(StripChartOptions{}.IsValid(&why)) << why;
  EXPECT_TRUE((ImageCompareOptions{/*channel_tolerance=*/3, /*max_differing_pixels=*/40}.IsValid(&why))) << why;
}

TEST(GoldenOptions, EntryPointsRejectInvalidOptionsWithTheRule) {
  ImageCompareOptions compare;
  compare.channel_tolerance = -1;
  EXPECT_EQ(InvalidArgumentOf([&] { CompareImages(Image{}, Image{}, compare); }),
            "CompareImages: channel_tolerance must be in [0, 255], got -1");
  SnapshotOptions snapshot;
  snapshot.text_scale = 0;
  EXPECT_EQ(InvalidArgumentOf([&] { RenderSnapshot(SnapshotScene{}, snapshot); }),
            "RenderSnapshot: text_scale must be in [1, 8], got 0");
  EXPECT_EQ(InvalidArgumentOf([&] { ComputeSnapshotView(SnapshotScene{}, snapshot); }),
            "ComputeSnapshotView: text_scale must be in [1, 8], got 0");
  ChartOptions chart;
  chart.marker_size_px = -1.0;
  const std::vector<ChartSeries> loops = {{"odometry", {0, 0, 0}, {0.1, 0.2}}};
  EXPECT_EQ(InvalidArgumentOf([&] { RenderLoopErrorChart(loops, chart); }),
            "RenderLoopErrorChart: marker_size_px must be positive and finite, got -1");
  CurveChartOptions curve;
  curve.x_step = -1.0;
  const std::vector<CurveSeries> samples = {{"score", {0, 0, 0}, {1.0, 2.0}}};
  EXPECT_EQ(InvalidArgumentOf([&] { RenderCurveChart(samples, curve); }),
            "RenderCurveChart: x_step must be positive and finite, got -1");
}

}  // namespace
}  // namespace wb
