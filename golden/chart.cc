#include "golden/chart.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "golden/internal/bitmap_font.h"
#include "golden/internal/canvas.h"
#include "golden/renderer.h"

namespace wb {
namespace {

using internal::Canvas;
using internal::FormatTick;
using internal::NiceStepAtLeast;
using internal::TextWidthPx;

const Rgb8 kTextRgb{40, 40, 40};
const Rgb8 kGridRgb{225, 225, 225};
const Rgb8 kAxisRgb{90, 90, 90};
constexpr int kLegendSwatchPx = 36;
constexpr int kPanelGapPx = 28;

struct Layout {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // plot area [x0, x1) x [y0, y1)
  double panel_x = 0;
  int loops = 0;
  double y_step = 0.1;
  double y_top = 0.5;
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
    panel_w = std::max(panel_w, kLegendSwatchPx + 4 * s + TextWidthPx(one.label, s));
  }
  // About five horizontal grid lines, with a little headroom above the highest value.
  layout.y_step = max_rmse > 0.0 ? NiceStepAtLeast(max_rmse / 5.0) : 0.1;
  layout.y_top = std::max(1.0, std::ceil(max_rmse * 1.05 / layout.y_step)) * layout.y_step;

  const int margin = options.margin_px;
  const int line_h = internal::kLineHeight * s;
  // The y axis name sits above the plot, clear of the top tick label.
  double top = margin + line_h + internal::kGlyphRows * s;
  if (!options.title.empty()) top += internal::kGlyphRows * (s + 1) + line_h;
  layout.x0 = margin + TextWidthPx(FormatTick(layout.y_top, layout.y_step), s) + 4 * s;
  layout.y0 = top;
  layout.x1 = options.width_px - margin - panel_w - kPanelGapPx;
  layout.y1 = options.height_px - margin - internal::kGlyphRows * s - line_h - 3 * s;
  layout.panel_x = layout.x1 + kPanelGapPx;
  if (layout.x1 - layout.x0 < 64 || layout.y1 - layout.y0 < 64) {
    throw std::invalid_argument("RenderLoopErrorChart: " + std::to_string(options.width_px) +
                                " x " + std::to_string(options.height_px) +
                                " px leaves less than 64 px for the plot");
  }
  return layout;
}

ChartView ViewOf(const Layout& layout) {
  ChartView view;
  view.px_per_loop = (layout.x1 - layout.x0) / layout.loops;
  view.px_per_metre = (layout.y1 - layout.y0) / layout.y_top;
  view.origin_px = {layout.x0 - 0.5 * view.px_per_loop, layout.y1};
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

bool ChartOptions::IsValid(std::string* error) const {
  const auto fail = [error](const char* message) {
    if (error != nullptr) *error = message;
    return false;
  };
  if (width_px < 1 || width_px > 8192) return fail("width_px must be in 1..8192");
  if (height_px < 1 || height_px > 8192) return fail("height_px must be in 1..8192");
  if (margin_px < 0) return fail("margin_px must be >= 0");
  if (!(line_width_px > 0.0) || !std::isfinite(line_width_px)) {
    return fail("line_width_px must be > 0");
  }
  if (!(marker_size_px > 0.0) || !std::isfinite(marker_size_px)) {
    return fail("marker_size_px must be > 0");
  }
  if (text_scale < 1 || text_scale > 8) return fail("text_scale must be in 1..8");
  return true;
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
  const ChartView view = ViewOf(layout);
  const int s = options.text_scale;
  const double glyph_h = internal::kGlyphRows * s;
  const double line_h = internal::kLineHeight * s;
  Canvas canvas;

  // Horizontal grid and y tick labels; k counts steps so values do not accumulate error.
  const int y_ticks = static_cast<int>(std::lround(layout.y_top / layout.y_step));
  for (int k = 0; k <= y_ticks; ++k) {
    const double y = std::floor(view.ToPixel(0, k * layout.y_step).y());
    if (k > 0) canvas.FillRect(layout.x0, y, layout.x1, y + 1, kGridRgb);
    const std::string label = FormatTick(k * layout.y_step, layout.y_step);
    canvas.DrawText(layout.x0 - 4 * s - TextWidthPx(label, s), y - 0.5 * glyph_h, s, label,
                    kTextRgb);
  }
  // x ticks at every loop whose label does not run into the previous one.
  double last_label_right = -INFINITY;
  for (int loop = 1; loop <= layout.loops; ++loop) {
    const double x = std::floor(view.ToPixel(loop, 0).x());
    const std::string label = std::to_string(loop);
    const double label_left = x - 0.5 * TextWidthPx(label, s);
    if (label_left <= last_label_right + 3 * s) continue;
    canvas.FillRect(x, layout.y1, x + 1, layout.y1 + 2 * s, kAxisRgb);
    canvas.DrawText(label_left, layout.y1 + 3 * s, s, label, kTextRgb);
    last_label_right = label_left + TextWidthPx(label, s);
  }
  // Axes: left and bottom.
  canvas.FillRect(layout.x0 - 1, layout.y0, layout.x0, layout.y1 + 1, kAxisRgb);
  canvas.FillRect(layout.x0 - 1, layout.y1, layout.x1, layout.y1 + 1, kAxisRgb);
  canvas.DrawText(0.5 * (layout.x0 + layout.x1 - TextWidthPx(options.x_label, s)),
                  layout.y1 + 3 * s + line_h, s, options.x_label, kTextRgb);
  canvas.DrawText(layout.x0 - 4 * s - TextWidthPx("0.0", s), layout.y0 - line_h - 0.5 * glyph_h, s,
                  options.y_label, kTextRgb);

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

  double legend_y = layout.y0;
  for (size_t k = 0; k < series.size(); ++k) {
    const double mid = legend_y + 0.5 * glyph_h;
    canvas.FillSegment({layout.panel_x, mid}, {layout.panel_x + kLegendSwatchPx, mid},
                       options.line_width_px, series[k].rgb);
    DrawMarker({layout.panel_x + 0.5 * kLegendSwatchPx, mid}, options.marker_size_px,
               static_cast<int>(k), series[k].rgb, &canvas);
    canvas.DrawText(layout.panel_x + kLegendSwatchPx + 4 * s, legend_y, s, series[k].label,
                    kTextRgb);
    legend_y += line_h + 4 * s;
  }
  if (!options.title.empty()) {
    const int title_scale = s + 1;
    canvas.DrawText(0.5 * (layout.x0 + layout.x1 - TextWidthPx(options.title, title_scale)),
                    options.margin_px, title_scale, options.title, kTextRgb);
  }

  const std::unique_ptr<Renderer> renderer =
      CreateOffscreenRenderer(options.width_px, options.height_px);
  renderer->Clear(options.background_rgb);
  renderer->DrawTriangles(canvas.triangles(), PixelView(options.width_px, options.height_px));
  return renderer->ReadPixels();
}

}  // namespace wb
