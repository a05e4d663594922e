#include "golden/internal/chart_style.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "common/fields.h"
#include "common/option_rules.h"
#include "golden/internal/bitmap_font.h"
#include "golden/renderer.h"

namespace wb {
namespace internal {

// Larger figures than the renderer's framebuffers hold are refused (CreateOffscreenRenderer).
constexpr int kMaxFigurePx = 8192;
constexpr int kMaxTextScale = 8;

bool FigureSizeIsValid(int width_px, int height_px, int margin_px, int text_scale, std::string* why) {
  return RequireIn(width_px, 1, kMaxFigurePx, "[1, 8192]", "width_px", why) &&
         RequireIn(height_px, 1, kMaxFigurePx, "[1, 8192]", "height_px", why) &&
         RequireNotNegative(margin_px, "margin_px", why) &&
         RequireIn(text_scale, 1, kMaxTextScale, "[1, 8]", "text_scale", why);
}

bool WidthIsValid(const std::string& name, double width_px, std::string* why) {
  return Require(width_px > 0.0 && std::isfinite(width_px),
                 name + " must be positive and finite, got " + NumberText(width_px), why);
}

FigureFrame LayOutFrame(const FrameSpec& spec, const char* caller) {
  const int s = spec.text_scale;
  const int glyph_h = kGlyphRows * s;
  const int line_h = kLineHeight * s;
  double top = spec.margin_px;
  if (spec.has_title) top += kGlyphRows * TitleScale(s) + line_h;
  top += line_h + glyph_h;  // the y axis name, clear of the top tick label
  const double left = spec.margin_px + spec.y_tick_label_width_px + 4 * s;
  const double right = spec.width_px - spec.margin_px - spec.panel_width_px - kPanelGapPx;
  // Tick labels and the x axis name.
  const double bottom = spec.height_px - spec.margin_px - glyph_h - line_h - 3 * s;
  FigureFrame frame;
  frame.plot = {std::round(left), std::round(top), std::round(right), std::round(bottom)};
  frame.panel = {right + kPanelGapPx, top, static_cast<double>(spec.width_px - spec.margin_px),
                 bottom};
  if (frame.plot.width() < kMinPlotPx || frame.plot.height() < kMinPlotPx) {
    throw std::invalid_argument(std::string(caller) + ": " + std::to_string(spec.width_px) + " x " +
                                std::to_string(spec.height_px) + " px leaves less than " +
                                std::to_string(kMinPlotPx) +
                                " px for the plot (labels, legend, margin)");
  }
  return frame;
}

ValueAxis RoundedValueAxis(double max_value) {
  ValueAxis axis;
  if (max_value > 0.0) axis.step = NiceStepAtLeast(max_value / 5.0);
  axis.top = std::max(1.0, std::ceil(max_value * 1.05 / axis.step)) * axis.step;
  return axis;
}

ValueAxis RoundedValueRange(double min_value, double max_value) {
  if (!(min_value < 0.0)) return RoundedValueAxis(max_value);
  ValueAxis axis;
  axis.step = NiceStepAtLeast((max_value - min_value) / 5.0);
  axis.bottom = std::floor(min_value * 1.05 / axis.step) * axis.step;
  axis.top = std::ceil(max_value * 1.05 / axis.step) * axis.step;
  return axis;
}

double ValueRow(const ValueAxis& axis, const Box& plot, double v) {
  return std::floor(plot.y1 - plot.height() / (axis.top - axis.bottom) * (v - axis.bottom));
}

void DrawValueGrid(const ValueAxis& axis, const Box& plot, int text_scale, Canvas* canvas) {
  // Values count whole steps from 0 so they do not accumulate error.
  const long first = std::lround(axis.bottom / axis.step);
  const long last = std::lround(axis.top / axis.step);
  for (long k = first; k <= last; ++k) {
    const double y = ValueRow(axis, plot, k * axis.step);
    if (k > first) canvas->FillRect(plot.x0, y, plot.x1, y + 1, kChartGridRgb);
    DrawYTickLabel(FormatTick(k * axis.step, axis.step), plot, y, text_scale, canvas);
  }
}

double FirstPixelOfLine(double centre_px, int width_px) {
  return std::floor(centre_px - 0.5 * width_px + 0.5);
}

void DrawYTickLabel(const std::string& label, const Box& plot, double y_px, int text_scale,
                    Canvas* canvas) {
  canvas->DrawText(plot.x0 - 4 * text_scale - TextWidthPx(label, text_scale),
                   y_px - 0.5 * (kGlyphRows * text_scale), text_scale, label, kTextRgb);
}

bool XTickLabels::Draw(double x_px, const std::string& label, Canvas* canvas) {
  const int width_px = TextWidthPx(label, scale_);
  const double left_px = x_px - 0.5 * width_px;
  if (left_px <= last_right_px_ + 3 * scale_) return false;
  canvas->DrawText(left_px, plot_.y1 + 3 * scale_, scale_, label, kTextRgb);
  last_right_px_ = left_px + width_px;
  return true;
}

void DrawXTickMark(double x_px, const Box& plot, int text_scale, Canvas* canvas) {
  canvas->FillRect(x_px, plot.y1, x_px + 1, plot.y1 + 2 * text_scale, kChartAxisRgb);
}

void DrawLeftAndBottomAxes(const Box& plot, Canvas* canvas) {
  canvas->FillRect(plot.x0 - 1, plot.y0, plot.x0, plot.y1 + 1, kChartAxisRgb);
  canvas->FillRect(plot.x0 - 1, plot.y1, plot.x1, plot.y1 + 1, kChartAxisRgb);
}

void DrawAxisNames(const Box& plot, const std::string& x_name, const std::string& y_name,
                   double y_name_left_px, int text_scale, Canvas* canvas) {
  const double line_h = kLineHeight * text_scale;
  canvas->DrawText(CentredLeftPx(plot, x_name, text_scale), plot.y1 + 3 * text_scale + line_h,
                   text_scale, x_name, kTextRgb);
  canvas->DrawText(y_name_left_px, plot.y0 - line_h - 0.5 * (kGlyphRows * text_scale), text_scale,
                   y_name, kTextRgb);
}

double CentredLeftPx(const Box& plot, const std::string& text, int scale) {
  return 0.5 * (plot.x0 + plot.x1 - TextWidthPx(text, scale));
}

void DrawTitle(const std::string& title, const Box& plot, double top_px, double min_left_px,
               int text_scale, Canvas* canvas) {
  const int scale = TitleScale(text_scale);
  canvas->DrawText(std::max(min_left_px, CentredLeftPx(plot, title, scale)), top_px, scale, title,
                   kTextRgb);
}

LegendColumn::LegendColumn(double left_px, double top_px, int swatch_width_px, int text_scale,
                           int row_gap_font_px)
    : left_px_(left_px),
      top_px_(top_px),
      swatch_width_px_(swatch_width_px),
      scale_(text_scale),
      row_gap_font_px_(row_gap_font_px) {}

int LegendColumn::RowWidthPx(const std::string& label, int swatch_width_px, int text_scale) {
  return swatch_width_px + 4 * text_scale + TextWidthPx(label, text_scale);
}

void LegendColumn::AddRow(const std::string& label,
                          const std::function<void(const Box& swatch)>& draw_swatch,
                          Canvas* canvas) {
  draw_swatch({left_px_, top_px_, left_px_ + swatch_width_px_, top_px_ + kGlyphRows * scale_});
  canvas->DrawText(left_px_ + swatch_width_px_ + 4 * scale_, top_px_, scale_, label, kTextRgb);
  top_px_ += (kLineHeight + row_gap_font_px_) * scale_;
}

Image RenderCanvas(const Canvas& canvas, int width_px, int height_px, Rgb8 background_rgb) {
  const std::unique_ptr<Renderer> renderer = CreateOffscreenRenderer(width_px, height_px);
  renderer->Clear(background_rgb);
  renderer->DrawTriangles(canvas.triangles(), PixelView(width_px, height_px));
  return renderer->ReadPixels();
}

}  // namespace internal

}  // namespace wb
