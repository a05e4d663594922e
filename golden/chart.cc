#include "golden/chart.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "golden/internal/bitmap_font.h"
#include "golden/internal/canvas.h"
#include "golden/internal/chart_style.h"

namespace wb {
namespace {

using internal::Box;
using internal::Canvas;
using internal::FormatTick;
using internal::kChartLegendRowGapFontPx;
using internal::kChartLegendSwatchPx;
using internal::TextWidthPx;

struct Layout {
  internal::FigureFrame frame;
  int loops = 0;
  internal::ValueAxis y_axis;
};

Layout ComputeLayout(const std::vector<ChartSeries>& series, const ChartOptions& options) {
  std::string error;
  if (!options.IsValid(&error)) {
    throw std::invalid_argument("RenderLoopErrorChart: " + error);
  }
  if (series.empty()) throw std::invalid_argument("RenderLoopErrorChart: no series");
  Layout layout;
  double max_rmse = 0.0;
  int panel_w = 0;
  const int s = options.text_scale;
  for (const ChartSeries& one : series) {
    if (one.rmse_m.empty()) {
      throw std::invalid_argument("RenderLoopErrorChart: series '" + one.label + "' has no loops");
    }
    for (const double value : one.rmse_m) {
      if (std::isnan(value)) continue;
      if (!(value >= 0.0) || std::isinf(value)) {
        throw std::invalid_argument("RenderLoopErrorChart: series '" + one.label +
                                    "' has a negative or infinite RMSE");
      }
      max_rmse = std::max(max_rmse, value);
    }
    layout.loops = std::max(layout.loops, static_cast<int>(one.rmse_m.size()));
    panel_w = std::max(panel_w, internal::LegendColumn::RowWidthPx(one.label, kChartLegendSwatchPx, s));
  }
  layout.y_axis = internal::RoundedValueAxis(max_rmse);
  layout.frame = internal::LayOutFrame(
      internal::ChartFrameSpec(options, TextWidthPx(FormatTick(layout.y_axis.top, layout.y_axis.step), s), panel_w),
      "RenderLoopErrorChart");
  return layout;
}

ChartView ViewOf(const Layout& layout) {
  const Box& plot = layout.frame.plot;
  ChartView view;
  view.px_per_loop = (plot.x1 - plot.x0) / layout.loops;
  view.px_per_metre = (plot.y1 - plot.y0) / layout.y_axis.top;
  view.origin_px = {plot.x0 - 0.5 * view.px_per_loop, plot.y1};
  return view;
}

void DrawMarker(const Eigen::Vector2d& c, double size, int shape, const Rgb8& rgb, Canvas* canvas) {
  const double h = 0.5 * size;
  switch (shape % 3) {
    case 0:
      canvas->FillRect(c.x() - h, c.y() - h, c.x() + h, c.y() + h, rgb);
      break;
    case 1: {
      const double d = h * std::sqrt(2.0);  // same area as the square
      canvas->FillConvex(
          {{c.x(), c.y() - d}, {c.x() + d, c.y()}, {c.x(), c.y() + d}, {c.x() - d, c.y()}}, rgb);
      break;
    }
    default: {
      const double r = h * 1.4;
      canvas->FillConvex({{c.x(), c.y() - r},
                          {c.x() + r * 0.866, c.y() + 0.5 * r},
                          {c.x() - r * 0.866, c.y() + 0.5 * r}},
                         rgb);
      break;
    }
  }
}

}  // namespace

bool ChartOptions::IsValid(std::string* why) const {
  return internal::FigureSizeIsValid(width_px, height_px, margin_px, text_scale, why) &&
         internal::WidthIsValid("line_width_px", line_width_px, why) &&
         internal::WidthIsValid("marker_size_px", marker_size_px, why);
}

Eigen::Vector2d ChartView::ToPixel(double loop, double rmse_m) const {
  return {origin_px.x() + px_per_loop * loop, origin_px.y() - px_per_metre * rmse_m};
}

ChartView ComputeLoopErrorChartView(const std::vector<ChartSeries>& series,
                                    const ChartOptions& options) {
  return ViewOf(ComputeLayout(series, options));
}

Image RenderLoopErrorChart(const std::vector<ChartSeries>& series, const ChartOptions& options) {
  const Layout layout = ComputeLayout(series, options);
  const Box& plot = layout.frame.plot;
  const ChartView view = ViewOf(layout);
  const int s = options.text_scale;
  Canvas canvas;

  internal::DrawValueGrid(layout.y_axis, plot, s, &canvas);
  // x ticks at every loop whose label does not run into the previous one.
  internal::XTickLabels x_labels(plot, s);
  for (int loop = 1; loop <= layout.loops; ++loop) {
    const double x = std::floor(view.ToPixel(loop, 0).x());
    if (x_labels.Draw(x, std::to_string(loop), &canvas)) {
      internal::DrawXTickMark(x, plot, s, &canvas);
    }
  }
  internal::DrawLeftAndBottomAxes(plot, &canvas);
  internal::DrawAxisNames(plot, options.x_label, options.y_label,
                          plot.x0 - 4 * s - TextWidthPx("0.0", s), s, &canvas);

  for (size_t k = 0; k < series.size(); ++k) {
    const ChartSeries& one = series[k];
    std::vector<Eigen::Vector2d> run;  // consecutive loops with values
    const auto flush = [&] {
      canvas.FillPolyline(run, options.line_width_px, one.rgb);
      run.clear();
    };
    for (size_t i = 0; i < one.rmse_m.size(); ++i) {
      if (std::isnan(one.rmse_m[i])) {
        flush();
        continue;
      }
      run.push_back(view.ToPixel(static_cast<double>(i + 1), one.rmse_m[i]));
    }
    flush();
    for (size_t i = 0; i < one.rmse_m.size(); ++i) {
      if (std::isnan(one.rmse_m[i])) continue;
      DrawMarker(view.ToPixel(static_cast<double>(i + 1), one.rmse_m[i]), options.marker_size_px,
                 static_cast<int>(k), one.rgb, &canvas);
    }
  }

  internal::LegendColumn legend(layout.frame.panel.x0, plot.y0, kChartLegendSwatchPx, s,
                                kChartLegendRowGapFontPx);
  for (size_t k = 0; k < series.size(); ++k) {
    legend.AddRow(series[k].label, [&](const Box& swatch) {
      const double mid = 0.5 * (swatch.y0 + swatch.y1);
      canvas.FillSegment({swatch.x0, mid}, {swatch.x1, mid}, options.line_width_px, series[k].rgb);
      DrawMarker({0.5 * (swatch.x0 + swatch.x1), mid}, options.marker_size_px, static_cast<int>(k),
                 series[k].rgb, &canvas);
    }, &canvas);
  }
  if (!options.title.empty()) internal::DrawTitle(options.title, plot, options.margin_px, options.margin_px, s, &canvas);

  return internal::RenderCanvas(canvas, options.width_px, options.height_px, options.background_rgb);
}

}  // namespace wb
