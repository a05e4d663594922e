// RenderStripChart: deterministic pixels; the axis, the odometry line, dots, bars
// and whiskers where ComputeStripChartView puts them; invalid input rejected.

#include "golden/strip_chart.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/common/broken_rule.h"
#include "tests/golden/pixel_at.h"

namespace wb {
namespace {

const Rgb8 kWhite{255, 255, 255};
const Rgb8 kOdometryRgb{142, 68, 173};
const Rgb8 kCoreRgb{0, 114, 189};
const Rgb8 kThesisRgb{217, 83, 25};

// Five seeds of two estimators, from -10 % to +20 %, with made-up intervals.
std::vector<StripGroup> TwoEstimators() {
  return {{"thesis", kThesisRgb, {-10.0, -4.0, 2.0, -6.0, 3.0}, -3.0, -9.0, 3.0},
          {"core", kCoreRgb, {12.0, 20.0, 8.0, 15.0, 10.0}, 13.0, 7.0, 19.0}};
}

StripChartOptions WithOdometryPurple() {
  StripChartOptions options;
  options.zero_rgb = kOdometryRgb;
  return options;
}

TEST(StripChart, TwoRendersOfTheSameInputsArePixelIdentical) {
  StripChartOptions options = WithOdometryPurple();
  options.title = "line: difference to odometry per seed";
  const Image first = RenderStripChart(TwoEstimators(), options);
  const Image second = RenderStripChart(TwoEstimators(), options);
  ASSERT_EQ(first.width, options.width_px);
  ASSERT_EQ(first.height, options.height_px);
  EXPECT_EQ(first.rgba, second.rgba);
}

// Values -10..+20 % give an axis from -20 to +30 % in steps of 10. At the
// defaults the plot's rows are 56 (24 margin + 18 y axis name + 14 glyph) to
// 458 (520 - 24 margin - 14 glyph - 18 x axis name - 6), so 0 % sits 20 / 50 of
// 402 rows above 458: row 297.2. Its columns are 66 (24 margin + 34 for "-20"
// + 8) to 578 (900 - 24 margin - 270 legend - 28 gap): the two groups' centres
// 128 and 384 columns in.
TEST(StripChart, PutsKnownValuesAtKnownPixels) {
  const StripChartView view = ComputeStripChartView(TwoEstimators(), StripChartOptions{});
  EXPECT_NEAR(view.ToPixel(0, 30.0).y(), 56.0, 1e-9);
  EXPECT_NEAR(view.ToPixel(0, -20.0).y(), 458.0, 1e-9);
  EXPECT_NEAR(view.ToPixel(0, 0.0).y(), 297.2, 1e-9);
  EXPECT_NEAR(view.ToPixel(0, 0.0).x(), 194.0, 1e-9);
  EXPECT_NEAR(view.ToPixel(1, 0.0).x(), 450.0, 1e-9);
  // Five dots 16 px apart, their middle half a whisker gap (6 px) left of the group's centre.
  EXPECT_NEAR(view.DotPixel(1, 0, 5, 0.0).x(), 450.0 - 32.0 - 6.0, 1e-9);
  EXPECT_NEAR(view.DotPixel(1, 4, 5, 0.0).x(), 450.0 + 32.0 - 6.0, 1e-9);
  EXPECT_NEAR(view.WhiskerX(1), 450.0 + 32.0 + 6.0, 1e-9);
}

TEST(StripChart, PutsAZeroDifferenceOnTheOdometryLine) {
  const std::vector<StripGroup> groups = TwoEstimators();
  const StripChartOptions options = WithOdometryPurple();
  const Image image = RenderStripChart(groups, options);
  const StripChartView view = ComputeStripChartView(groups, options);
  // Between the groups and at the plot's ends, two rows thick.
  for (const double group : {-0.45, 0.5, 1.45}) {
    const Eigen::Vector2d p = view.ToPixel(group, 0.0);
    EXPECT_EQ(PixelAt(image, p), kOdometryRgb) << "group " << group;
    EXPECT_EQ(PixelAt(image, p - Eigen::Vector2d(0, 3)), kWhite) << "group " << group;
    EXPECT_EQ(PixelAt(image, p + Eigen::Vector2d(0, 3)), kWhite) << "group " << group;
  }
}

TEST(StripChart, DrawsEverySeedAsADotWhereTheViewPutsIt) {
  const std::vector<StripGroup> groups = TwoEstimators();
  const Image image = RenderStripChart(groups, WithOdometryPurple());
  const StripChartView view = ComputeStripChartView(groups, WithOdometryPurple());
  for (size_t k = 0; k < groups.size(); ++k) {
    const size_t n = groups[k].values.size();
    for (size_t i = 0; i < n; ++i) {
      const Eigen::Vector2d centre = view.DotPixel(static_cast<int>(k), i, n, groups[k].values[i]);
      EXPECT_EQ(PixelAt(image, centre), groups[k].rgb) << groups[k].label << " seed " << i;
      // One dot in the column: its colour over about a diameter of rows, nowhere else.
      int coloured_rows = 0;
      for (int row = 0; row < image.height; ++row) {
        coloured_rows += PixelAt(image, {centre.x(), row + 0.5}) == groups[k].rgb;
      }
      EXPECT_GE(coloured_rows, 8) << groups[k].label << " seed " << i;
      EXPECT_LE(coloured_rows, 11) << groups[k].label << " seed " << i;
    }
  }
}

TEST(StripChart, DrawsTheMeanAsABarAndTheIntervalAsAWhiskerBesideTheDots) {
  const std::vector<StripGroup> groups = TwoEstimators();
  const StripChartOptions options = WithOdometryPurple();
  const Image image = RenderStripChart(groups, options);
  const StripChartView view = ComputeStripChartView(groups, options);
  const double whisker_x = view.WhiskerX(1);
  // core: mean 13, interval 7 to 19.
  for (const double value : {7.0, 10.0, 13.0, 16.0, 19.0}) {
    EXPECT_EQ(PixelAt(image, {whisker_x, view.ToPixel(1, value).y()}), options.summary_rgb) << value;
  }
  EXPECT_EQ(PixelAt(image, {whisker_x, view.ToPixel(1, 19.0).y() - 4}), kWhite);
  EXPECT_EQ(PixelAt(image, {whisker_x, view.ToPixel(1, 7.0).y() + 4}), kWhite);
  // The bar runs between the dots: halfway from dot 0 to dot 1.
  const double between_x = 0.5 * (view.DotPixel(1, 0, 5, 0).x() + view.DotPixel(1, 1, 5, 0).x());
  EXPECT_EQ(PixelAt(image, {between_x, view.ToPixel(1, 13.0).y()}), options.summary_rgb);
  EXPECT_EQ(PixelAt(image, {between_x, view.ToPixel(1, 13.0).y() - 4}), kWhite);
}

TEST(StripChart, DrawsNoWhiskerWithoutAnInterval) {
  const std::vector<StripGroup> one_seed = {{"core", kCoreRgb, {12.0}, 12.0}};
  const StripChartOptions options = WithOdometryPurple();
  const Image image = RenderStripChart(one_seed, options);
  const StripChartView view = ComputeStripChartView(one_seed, options);
  EXPECT_EQ(PixelAt(image, view.DotPixel(0, 0, 1, 12.0)), kCoreRgb);
  EXPECT_EQ(PixelAt(image, {view.WhiskerX(0), view.ToPixel(0, 12.0).y()}), options.summary_rgb);  // the bar
  EXPECT_EQ(PixelAt(image, {view.WhiskerX(0), view.ToPixel(0, 12.0).y() - 6}), kWhite);
}

TEST(StripChart, SpacesManySeedsOverHalfTheirColumn) {
  const std::vector<StripGroup> hundred = {{"core", kCoreRgb, std::vector<double>(100, 5.0), 5.0, 5.0, 5.0}};
  const StripChartView view = ComputeStripChartView(hundred, StripChartOptions{});
  EXPECT_DOUBLE_EQ(view.dot_spacing_px, 0.5 * view.px_per_group / 99.0);
  EXPECT_NEAR(view.DotPixel(0, 99, 100, 5.0).x() - view.DotPixel(0, 0, 100, 5.0).x(), 0.5 * view.px_per_group,
              1e-9);
}

TEST(StripChart, RejectsGroupsItCannotDraw) {
  const auto message = [](std::vector<StripGroup> groups) {
    return InvalidArgumentOf([&] { RenderStripChart(groups); });
  };
  EXPECT_EQ(message({}), "RenderStripChart: no groups");
  EXPECT_EQ(message({{"core", kCoreRgb, {}, 0.0}}), "RenderStripChart: group 'core' has no values");
  EXPECT_EQ(message({{"core", kCoreRgb, {1.0, NAN}, 1.0}}),
            "RenderStripChart: group 'core' has a value that is not finite");
  EXPECT_EQ(message({{"core", kCoreRgb, {1.0}, INFINITY}}),
            "RenderStripChart: group 'core' has a mean that is not finite");
  EXPECT_EQ(message({{"core", kCoreRgb, {1.0, 2.0}, 1.5, 3.0, 0.0}}),
            "RenderStripChart: group 'core' needs an interval of finite low <= high, or NaN for none");
  EXPECT_EQ(message({{"core", kCoreRgb, {1.0, 2.0}, 1.5, 0.0, NAN}}),
            "RenderStripChart: group 'core' needs an interval of finite low <= high, or NaN for none");
  StripChartOptions options;
  options.dot_spacing_px = 0.0;
  EXPECT_EQ(InvalidArgumentOf([&] { ComputeStripChartView(TwoEstimators(), options); }),
            "RenderStripChart: dot_spacing_px must be positive and finite, got 0");
}

}  // namespace
}  // namespace wb
