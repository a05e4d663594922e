// RenderCurveChart: deterministic pixels; samples, gaps, reference lines, bands and
// axes where ComputeCurveChartView puts them; invalid input rejected.

#include "golden/curve_chart.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "golden/internal/chart_style.h"
#include "tests/golden/pixel_at.h"

namespace wb {
namespace {

const Rgb8 kWhite{255, 255, 255};
const Rgb8 kAxisRgb{90, 90, 90};
const Rgb8 kSeriesRgb{0, 110, 220};
const Rgb8 kThresholdRgb{220, 60, 40};
const Rgb8 kTurnEndRgb{30, 160, 60};
const Rgb8 kBandRgb{255, 235, 200};

// 'n' samples of 'value' at x = 0, 1, ..., n - 1.
std::vector<CurveSeries> Flat(double value, int n = 100) {
  return {{"score", kSeriesRgb, std::vector<double>(n, value)}};
}

CurveChartOptions WithThresholdAndTurnEnd() {
  CurveChartOptions options;
  options.title = "Calibration";
  options.horizontal_lines = {{"threshold", 0.55, kThresholdRgb}};
  options.vertical_lines = {{"turn end", 30.25, kTurnEndRgb}};
  return options;
}

TEST(CurveChart, TwoRendersOfTheSameInputsArePixelIdentical) {
  std::vector<CurveSeries> series = Flat(0.2, 2000);
  for (size_t i = 0; i < series[0].y.size(); ++i) series[0].y[i] += 0.1 * std::sin(0.05 * i);
  CurveChartOptions options = WithThresholdAndTurnEnd();
  options.bands = {{"novel turn", 0.0, 1000.0, kBandRgb}};
  const Image first = RenderCurveChart(series, options);
  const Image second = RenderCurveChart(series, options);
  ASSERT_EQ(first.width, options.width_px);
  ASSERT_EQ(first.height, options.height_px);
  EXPECT_EQ(first.rgba, second.rgba);
}

TEST(CurveChart, ThresholdLineIsDrawnAtThePixelRowTheViewMapsItsValueTo) {
  const std::vector<CurveSeries> series = Flat(0.2);
  const CurveChartOptions options = WithThresholdAndTurnEnd();
  const Image image = RenderCurveChart(series, options);
  const CurveChartView view = ComputeCurveChartView(series, options);
  // Across the whole plot, two pixels thick, nothing three rows off.
  for (const double x : {0.5, 50.0, 98.5}) {
    const Eigen::Vector2d p = view.ToPixel(x, 0.55);
    EXPECT_EQ(PixelAt(image, p), kThresholdRgb) << "x " << x;
    EXPECT_EQ(PixelAt(image, p - Eigen::Vector2d(0, 3)), kWhite) << "x " << x;
    EXPECT_EQ(PixelAt(image, p + Eigen::Vector2d(0, 3)), kWhite) << "x " << x;
  }
}

TEST(CurveChart, TurnEndLineIsDrawnAtThePixelColumnTheViewMapsItsValueTo) {
  const std::vector<CurveSeries> series = Flat(0.2);
  const CurveChartOptions options = WithThresholdAndTurnEnd();
  const Image image = RenderCurveChart(series, options);
  const CurveChartView view = ComputeCurveChartView(series, options);
  const Eigen::Vector2d p = view.ToPixel(30.25, 0.3);  // between grid lines
  EXPECT_EQ(PixelAt(image, p), kTurnEndRgb);
  EXPECT_EQ(PixelAt(image, p - Eigen::Vector2d(3, 0)), kWhite);
  EXPECT_EQ(PixelAt(image, p + Eigen::Vector2d(3, 0)), kWhite);
}

TEST(CurveChart, EverySampleLiesOnItsCurve) {
  // A zigzag: a sample drawn one x_step off would land on a different height.
  CurveSeries zigzag{"zigzag", kSeriesRgb, {}};
  for (int i = 0; i < 40; ++i) zigzag.y.push_back(i % 2 == 0 ? 0.2 : 0.8);
  CurveChartOptions options;
  options.x_start = 2.0;
  options.x_step = 0.25;
  const Image image = RenderCurveChart({zigzag}, options);
  const CurveChartView view = ComputeCurveChartView({zigzag}, options);
  for (size_t i = 0; i < zigzag.y.size(); ++i) {
    EXPECT_EQ(PixelAt(image, view.ToPixel(2.0 + 0.25 * i, zigzag.y[i])), kSeriesRgb)
        << "sample " << i;
  }
}

TEST(CurveChart, NanSamplesLeaveAGapInAThousandsOfSamplesCurve) {
  // 0.45: between the grid lines at 0.4 and 0.5.
  std::vector<CurveSeries> series = Flat(0.45, 3000);
  for (int i = 1400; i < 1600; ++i) series[0].y[i] = NAN;
  CurveChartOptions options;
  options.x_step = 0.04;
  const Image image = RenderCurveChart(series, options);
  const CurveChartView view = ComputeCurveChartView(series, options);
  const auto at_sample = [&](int i) { return PixelAt(image, view.ToPixel(0.04 * i, 0.45)); };
  EXPECT_EQ(at_sample(1000), kSeriesRgb);
  EXPECT_EQ(at_sample(1399), kSeriesRgb);
  EXPECT_EQ(at_sample(1600), kSeriesRgb);
  // A flat curve joined over the gap would run straight through here.
  EXPECT_EQ(at_sample(1500), kWhite);
}

TEST(CurveChart, BandsTintTheirXRangeAndNothingOutside) {
  // Series at 0.9: the y axis runs to 1.0 with grid lines every 0.2, so the row of
  // 0.3 holds nothing but background, bands and the axis (the legend's four rows
  // end higher up).
  const std::vector<CurveSeries> series = Flat(0.9);
  CurveChartOptions options;
  options.bands = {{"familiar turn", 20.0, 40.0, kBandRgb},
                   {"beyond the samples", 90.0, 200.0, kBandRgb},
                   {"before the samples", -10.0, 5.0, kBandRgb}};
  const Image image = RenderCurveChart(series, options);
  const CurveChartView view = ComputeCurveChartView(series, options);
  const double row = view.ToPixel(0.0, 0.3).y();
  const auto column_of = [&](double x) { return std::round(view.ToPixel(x, 0.0).x()); };
  const auto in_band = [&](double column) {
    return (column >= column_of(0.0) && column < column_of(5.0)) ||
           (column >= column_of(20.0) && column < column_of(40.0)) ||
           (column >= column_of(90.0) && column < column_of(99.0));
  };
  for (double column = 0; column < image.width; ++column) {
    const Rgb8 pixel = PixelAt(image, {column, row});
    if (in_band(column)) {
      EXPECT_EQ(pixel, kBandRgb) << "column " << column;
    } else {
      EXPECT_NE(pixel, kBandRgb) << "column " << column;
    }
  }
  // Left of the plot the y axis, not the band that starts before the samples.
  EXPECT_EQ(PixelAt(image, {column_of(0.0) - 1, row}), kAxisRgb);
}

TEST(CurveChart, AxesRunFromXStartToTheLastSampleAndFromZero) {
  const std::vector<CurveSeries> series = {{"score", kSeriesRgb, std::vector<double>(21, 0.4)}};
  CurveChartOptions options;
  options.x_start = 5.0;
  options.x_step = 0.5;  // last sample at x = 15
  const Image image = RenderCurveChart(series, options);
  const CurveChartView view = ComputeCurveChartView(series, options);
  // The y axis one column left of x_start, the x axis on the row of 0 up to the
  // column before the last sample's (half-pixel offsets: clear of rounding).
  EXPECT_EQ(PixelAt(image, view.ToPixel(5.0, 0.2) - Eigen::Vector2d(0.5, 0)), kAxisRgb);
  EXPECT_EQ(PixelAt(image, view.ToPixel(10.0, 0.0) + Eigen::Vector2d(0, 0.5)), kAxisRgb);
  EXPECT_EQ(PixelAt(image, view.ToPixel(15.0, 0.0) + Eigen::Vector2d(-0.5, 0.5)), kAxisRgb);
  EXPECT_EQ(PixelAt(image, view.ToPixel(15.0, 0.0) + Eigen::Vector2d(1.5, 0.5)), kWhite);
}

TEST(CurveChart, YAxisReachesARoundedMaximumOverSeriesAndHorizontalLines) {
  const std::vector<CurveSeries> series = Flat(0.9);
  CurveChartOptions options;
  options.horizontal_lines = {{"threshold", 1.7, kThresholdRgb}};
  const Image image = RenderCurveChart(series, options);
  const CurveChartView view = ComputeCurveChartView(series, options);
  // 1.7 with headroom rounds up to 2.0 (steps of 0.5): the y axis ends on that row.
  const Eigen::Vector2d top = view.ToPixel(0.0, 2.0) + Eigen::Vector2d(-0.5, 0.5);
  EXPECT_EQ(PixelAt(image, top), kAxisRgb);
  EXPECT_NE(PixelAt(image, top - Eigen::Vector2d(0, 1)), kAxisRgb);
}

// Whether any pixel right of column 'left_px' has colour 'rgb'.
bool HasColourRightOf(const Image& image, double left_px, const Rgb8& rgb) {
  for (int row = 0; row < image.height; ++row) {
    for (int column = static_cast<int>(left_px) + 1; column < image.width; ++column) {
      if (PixelAt(image, {column, row}) == rgb) return true;
    }
  }
  return false;
}

TEST(CurveChart, UnlabelledEntriesStayOutOfTheLegendAndLeaveTheRoomToThePlot) {
  std::vector<CurveSeries> series = Flat(0.2);
  series[0].label.clear();
  CurveChartOptions options;
  options.horizontal_lines = {{"", 0.5, kThresholdRgb}};
  const CurveChartView unlabelled = ComputeCurveChartView(series, options);
  const double plot_right_px = unlabelled.ToPixel(99.0, 0.0).x();
  // No legend panel: only the gap between plot and panel is left of the margin.
  EXPECT_EQ(std::round(plot_right_px),
            options.width_px - options.margin_px - internal::kPanelGapPx);
  EXPECT_FALSE(HasColourRightOf(RenderCurveChart(series, options), plot_right_px, kThresholdRgb));

  options.horizontal_lines[0].label = "threshold";
  const CurveChartView labelled = ComputeCurveChartView(series, options);
  EXPECT_LT(labelled.px_per_x, unlabelled.px_per_x);
  EXPECT_TRUE(HasColourRightOf(RenderCurveChart(series, options), labelled.ToPixel(99.0, 0.0).x(),
                               kThresholdRgb));
}

TEST(CurveChart, InvalidInputThrows) {
  const auto throws = [](const std::vector<CurveSeries>& series, const CurveChartOptions& options) {
    EXPECT_THROW(RenderCurveChart(series, options), std::invalid_argument);
    EXPECT_THROW(ComputeCurveChartView(series, options), std::invalid_argument);
  };
  const CurveChartOptions ok;
  throws({}, ok);
  std::vector<CurveSeries> series = Flat(0.2);
  series.push_back({"empty", kSeriesRgb, {}});
  throws(series, ok);
  for (const double bad : {HUGE_VAL, -HUGE_VAL, -0.1}) {
    series = Flat(0.2);
    series[0].y[3] = bad;
    throws(series, ok);
  }
  series = Flat(0.2);
  CurveChartOptions options;
  options.x_step = 0.0;
  throws(series, options);
  options = ok;
  options.horizontal_lines = {{"threshold", NAN, kThresholdRgb}};
  throws(series, options);
  options = ok;
  options.vertical_lines = {{"turn end", INFINITY, kTurnEndRgb}};
  throws(series, options);
  options = ok;
  options.bands = {{"backwards", 40.0, 20.0, kBandRgb}};
  throws(series, options);
  options = ok;
  options.width_px = 200;  // leaves no 64 px for the plot
  throws(series, options);
}

}  // namespace
}  // namespace wb
