// RenderLoopErrorChart: deterministic pixels, markers where the view puts them.

#include "golden/chart.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace wb {
namespace {

std::vector<ChartSeries> MakeSeries() {
  return {{"odometry", {150, 60, 170}, {0.313, 0.475, 0.631}},
          {"thesis", {120, 120, 120}, {0.21, NAN, 0.30}},
          {"core", {0, 110, 220}, {0.08, 0.11, 0.12}}};
}

Rgb8 PixelAt(const Image& image, const Eigen::Vector2d& p_px) {
  const size_t i = (static_cast<size_t>(std::floor(p_px.y())) * image.width +
                    static_cast<size_t>(std::floor(p_px.x()))) *
                   4;
  return {image.rgba[i], image.rgba[i + 1], image.rgba[i + 2]};
}

TEST(LoopErrorChart, TwoRendersArePixelIdentical) {
  const Image first = RenderLoopErrorChart(MakeSeries());
  const Image second = RenderLoopErrorChart(MakeSeries());
  ASSERT_EQ(first.width, ChartOptions{}.width_px);
  EXPECT_EQ(first.rgba, second.rgba);
}

TEST(LoopErrorChart, MarkersSitAtTheirLoopAndRmse) {
  const std::vector<ChartSeries> series = MakeSeries();
  const ChartOptions options;
  const Image image = RenderLoopErrorChart(series, options);
  const ChartView view = ComputeLoopErrorChartView(series, options);
  for (const ChartSeries& one : series) {
    for (size_t i = 0; i < one.rmse_m.size(); ++i) {
      if (std::isnan(one.rmse_m[i])) continue;
      EXPECT_EQ(PixelAt(image, view.ToPixel(i + 1.0, one.rmse_m[i])), one.rgb)
          << one.label << " loop " << i + 1;
    }
  }
  // Loop 1 left of loop 3; larger RMSE higher up.
  EXPECT_LT(view.ToPixel(1, 0).x(), view.ToPixel(3, 0).x());
  EXPECT_LT(view.ToPixel(1, 0.6).y(), view.ToPixel(1, 0.1).y());
  // The missing thesis value leaves a gap: no grey where its line would run.
  const Eigen::Vector2d gap = view.ToPixel(2.0, 0.5 * (0.21 + 0.30));
  EXPECT_NE(PixelAt(image, gap), series[1].rgb);
}

// Independent of ChartView's own arithmetic: the drawn axes sit at loop 0.5
// (y axis, one column left of it) and RMSE 0 (x axis).
TEST(LoopErrorChart, AxesSitAtLoopHalfAndZeroRmse) {
  const Rgb8 axis{90, 90, 90};
  const std::vector<ChartSeries> series = MakeSeries();
  const Image image = RenderLoopErrorChart(series);
  const ChartView view = ComputeLoopErrorChartView(series, ChartOptions{});
  EXPECT_EQ(PixelAt(image, view.ToPixel(0.5, 0.4) - Eigen::Vector2d(1, 0)), axis);
  EXPECT_EQ(PixelAt(image, view.ToPixel(2.5, 0.0)), axis);
}

TEST(LoopErrorChart, RejectsBadInput) {
  EXPECT_THROW(RenderLoopErrorChart({}), std::invalid_argument);
  std::vector<ChartSeries> series = MakeSeries();
  series[0].rmse_m[1] = -0.1;
  EXPECT_THROW(RenderLoopErrorChart(series), std::invalid_argument);
  series = MakeSeries();
  series[2].rmse_m.clear();
  EXPECT_THROW(RenderLoopErrorChart(series), std::invalid_argument);
  ChartOptions options;
  options.marker_size_px = 0.0;
  EXPECT_THROW(RenderLoopErrorChart(MakeSeries(), options), std::invalid_argument);
}

}  // namespace
}  // namespace wb
