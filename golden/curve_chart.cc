#include "golden/curve_chart.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>

#include "common/fields.h"
#include "common/option_rules.h"
#include "golden/internal/bitmap_font.h"
#include "golden/internal/canvas.h"
#include "golden/internal/chart_style.h"

namespace wb {
namespace {

using internal::Box;
using internal::Canvas;
using internal::FirstPixelOfLine;
using internal::FormatTick;
using internal::kChartLegendRowGapFontPx;
using internal::kChartLegendSwatchPx;
using internal::TextWidthPx;

constexpr const char* kCaller = "RenderCurveChart";
// Legend swatch of a series: at least this thick, or a thin line is hard to see.
constexpr double kMinSwatchLineWidthPx = 3.0;
// Ticks on the x axis at least this many font pixels apart.
constexpr int kMinXTickSpacingFontPx = 30;

struct Layout {
  internal::FigureFrame frame;
  internal::ValueAxis y_axis;
  double x_min = 0.0;
  double x_max = 1.0;
};

// The label of every series, line and band (an empty one makes no legend row).
template <typename Visit>
void ForEachLegendLabel(const std::vector<CurveSeries>& series, const CurveChartOptions& options,
                        Visit visit) {
  for (const CurveSeries& one : series) visit(one.label);
  for (const CurveChartOptions::Line& line : options.horizontal_lines) visit(line.label);
  for (const CurveChartOptions::Line& line : options.vertical_lines) visit(line.label);
  for (const CurveChartOptions::Band& band : options.bands) visit(band.label);
}

Layout ComputeLayout(const std::vector<CurveSeries>& series, const CurveChartOptions& options) {
  std::string error;
  if (!options.IsValid(&error)) throw std::invalid_argument(std::string(kCaller) + ": " + error);
  if (series.empty()) throw std::invalid_argument(std::string(kCaller) + ": no series");
  double max_y = 0.0;
  size_t samples = 0;
  for (const CurveSeries& one : series) {
    if (one.y.empty()) {
      throw std::invalid_argument(std::string(kCaller) + ": series '" + one.label +
                                  "' has no samples");
    }
    for (const double value : one.y) {
      if (std::isnan(value)) continue;
      if (!(value >= 0.0) || std::isinf(value)) {
        throw std::invalid_argument(std::string(kCaller) + ": series '" + one.label +
                                    "' has a negative or infinite value");
      }
      max_y = std::max(max_y, value);
    }
    samples = std::max(samples, one.y.size());
  }
  for (const CurveChartOptions::Line& line : options.horizontal_lines) {
    max_y = std::max(max_y, line.value);
  }

  Layout layout;
  layout.y_axis = internal::RoundedValueAxis(max_y);
  layout.x_min = options.x_start;
  layout.x_max = options.x_start + static_cast<double>(std::max<size_t>(samples - 1, 1)) *
                                       options.x_step;
  const int s = options.text_scale;
  int panel_w = 0;
  ForEachLegendLabel(series, options, [&](const std::string& label) {
    if (!label.empty()) {
      panel_w = std::max(panel_w, internal::LegendColumn::RowWidthPx(label, kChartLegendSwatchPx, s));
    }
  });
  layout.frame = internal::LayOutFrame(
      internal::ChartFrameSpec(options, TextWidthPx(FormatTick(layout.y_axis.top, layout.y_axis.step), s), panel_w),
      kCaller);
  return layout;
}

CurveChartView ViewOf(const Layout& layout) {
  const Box& plot = layout.frame.plot;
  CurveChartView view;
  view.px_per_x = plot.width() / (layout.x_max - layout.x_min);
  view.px_per_y = plot.height() / layout.y_axis.top;
  view.origin_px = {plot.x0 - view.px_per_x * layout.x_min, plot.y1};
  return view;
}

// x ticks at round steps, at least kMinXTickSpacingFontPx apart; a label that
// would run into the previous one is left out, and so is its tick mark.
void DrawXTicks(const Layout& layout, const CurveChartView& view, int s, Canvas* canvas) {
  const Box& plot = layout.frame.plot;
  const double step = internal::NiceStepAtLeast(kMinXTickSpacingFontPx * s / view.px_per_x);
  // The slack keeps a tick exactly at either end despite rounding in x_min / step.
  const long first = static_cast<long>(std::ceil(layout.x_min / step - 1e-9));
  const long last = static_cast<long>(std::floor(layout.x_max / step + 1e-9));
  internal::XTickLabels labels(plot, s);
  for (long k = first; k <= last; ++k) {
    const double x = std::floor(view.ToPixel(k * step, 0.0).x());
    if (labels.Draw(x, FormatTick(k * step, step), canvas)) {
      internal::DrawXTickMark(x, plot, s, canvas);
    }
  }
}

void DrawBands(const CurveChartOptions& options, const Layout& layout, const CurveChartView& view,
               Canvas* canvas) {
  const Box& plot = layout.frame.plot;
  for (const CurveChartOptions::Band& band : options.bands) {
    const double x0 = std::round(view.ToPixel(std::max(band.x0, layout.x_min), 0.0).x());
    const double x1 = std::round(view.ToPixel(std::min(band.x1, layout.x_max), 0.0).x());
    if (x0 < x1) canvas->FillRect(x0, plot.y0, x1, plot.y1, band.rgb);
  }
}

void DrawSeries(const std::vector<CurveSeries>& series, const CurveChartOptions& options,
                const CurveChartView& view, Canvas* canvas) {
  for (const CurveSeries& one : series) {
    std::vector<Eigen::Vector2d> run;  // consecutive samples with values
    run.reserve(one.y.size());
    const auto flush = [&] {
      canvas->FillPolyline(run, options.line_width_px, one.rgb);
      run.clear();
    };
    for (size_t i = 0; i < one.y.size(); ++i) {
      if (std::isnan(one.y[i])) {
        flush();
        continue;
      }
      // From the index, not by adding x_step up, so thousands of samples do not drift.
      run.push_back(view.ToPixel(options.x_start + static_cast<double>(i) * options.x_step,
                                 one.y[i]));
    }
    flush();
  }
}

void DrawLegend(const std::vector<CurveSeries>& series, const CurveChartOptions& options,
                const Layout& layout, Canvas* canvas) {
  const int s = options.text_scale;
  const int w = options.reference_line_width_px;
  internal::LegendColumn legend(layout.frame.panel.x0, layout.frame.plot.y0, kChartLegendSwatchPx, s,
                                kChartLegendRowGapFontPx);
  const auto row = [&](const std::string& label, const std::function<void(const Box&)>& swatch) {
    if (!label.empty()) legend.AddRow(label, swatch, canvas);
  };
  for (const CurveSeries& one : series) {
    row(one.label, [&](const Box& box) {
      const double mid = 0.5 * (box.y0 + box.y1);
      canvas->FillSegment({box.x0, mid}, {box.x1, mid},
                          std::max(options.line_width_px, kMinSwatchLineWidthPx), one.rgb);
    });
  }
  for (const CurveChartOptions::Line& line : options.horizontal_lines) {
    row(line.label, [&](const Box& box) {
      const double y = FirstPixelOfLine(0.5 * (box.y0 + box.y1), w);
      canvas->FillRect(box.x0, y, box.x1, y + w, line.rgb);
    });
  }
  // Upright swatches tell vertical lines from series of the same colour.
  for (const CurveChartOptions::Line& line : options.vertical_lines) {
    row(line.label, [&](const Box& box) {
      const double x = FirstPixelOfLine(0.5 * (box.x0 + box.x1), w);
      canvas->FillRect(x, box.y0, x + w, box.y1, line.rgb);
    });
  }
  for (const CurveChartOptions::Band& band : options.bands) {
    row(band.label, [&](const Box& box) {
      canvas->FillRect(box.x0, box.y0, box.x1, box.y1, band.rgb);
    });
  }
}

}  // namespace

bool CurveChartOptions::IsValid(std::string* why) const {
  if (!internal::FigureSizeIsValid(width_px, height_px, margin_px, text_scale, why) ||
      !Require(std::isfinite(x_start), "x_start must be finite, got " + NumberText(x_start), why) ||
      !internal::WidthIsValid("x_step", x_step, why)) {
    return false;
  }
  for (const Line& line : horizontal_lines) {
    if (!Require(line.value >= 0.0 && std::isfinite(line.value),
                 "horizontal line '" + line.label + "' must be at a finite value >= 0, got " + NumberText(line.value),
                 why)) {
      return false;
    }
  }
  for (const Line& line : vertical_lines) {
    if (!Require(std::isfinite(line.value),
                 "vertical line '" + line.label + "' must be at a finite value, got " + NumberText(line.value), why)) {
      return false;
    }
  }
  for (const Band& band : bands) {
    if (!Require(std::isfinite(band.x0) && std::isfinite(band.x1) && band.x0 < band.x1,
                 "band '" + band.label + "' needs finite x0 < x1, got " + NumberText(band.x0) + " and " +
                     NumberText(band.x1),
                 why)) {
      return false;
    }
  }
  return internal::WidthIsValid("line_width_px", line_width_px, why) &&
         RequireIn(reference_line_width_px, 1, 16, "[1, 16]", "reference_line_width_px", why);
}

Eigen::Vector2d CurveChartView::ToPixel(double x, double y) const {
  return {origin_px.x() + px_per_x * x, origin_px.y() - px_per_y * y};
}

CurveChartView ComputeCurveChartView(const std::vector<CurveSeries>& series,
                                     const CurveChartOptions& options) {
  return ViewOf(ComputeLayout(series, options));
}

Image RenderCurveChart(const std::vector<CurveSeries>& series, const CurveChartOptions& options) {
  const Layout layout = ComputeLayout(series, options);
  const Box& plot = layout.frame.plot;
  const CurveChartView view = ViewOf(layout);
  const int s = options.text_scale;
  const int w = options.reference_line_width_px;
  Canvas canvas;

  // Back to front: bands, grid, vertical lines, series, horizontal lines (the
  // threshold stays visible over the curves), then the axes over the curves' ends.
  DrawBands(options, layout, view, &canvas);
  internal::DrawValueGrid(layout.y_axis, plot, s, &canvas);
  DrawXTicks(layout, view, s, &canvas);
  for (const CurveChartOptions::Line& line : options.vertical_lines) {
    if (line.value < layout.x_min || line.value > layout.x_max) continue;
    const double x = FirstPixelOfLine(view.ToPixel(line.value, 0.0).x(), w);
    canvas.FillRect(x, plot.y0, x + w, plot.y1, line.rgb);
  }
  DrawSeries(series, options, view, &canvas);
  for (const CurveChartOptions::Line& line : options.horizontal_lines) {
    const double y = FirstPixelOfLine(view.ToPixel(0.0, line.value).y(), w);
    canvas.FillRect(plot.x0, y, plot.x1, y + w, line.rgb);
  }
  internal::DrawLeftAndBottomAxes(plot, &canvas);
  internal::DrawAxisNames(plot, options.x_label, options.y_label, options.margin_px, s, &canvas);
  DrawLegend(series, options, layout, &canvas);
  if (!options.title.empty()) {
    internal::DrawTitle(options.title, plot, options.margin_px, options.margin_px, s, &canvas);
  }

  return internal::RenderCanvas(canvas, options.width_px, options.height_px, options.background_rgb);
}

}  // namespace wb
