#pragma once

// What the figures of golden/ share: the loop-error chart (chart.cc), the curve
// chart (curve_chart.cc), the strip chart (strip_chart.cc) and the map snapshot
// (snapshot.cc) have the same frame
// (title, axis names, plot, legend panel on the right), text colour, tick labels
// and legend rows. Keeping them here keeps the figures alike.

#include <functional>
#include <limits>
#include <string>

#include "golden/image.h"
#include "golden/internal/canvas.h"

namespace wb {
namespace internal {

const Rgb8 kTextRgb{40, 40, 40};
// Value grid and axes of the charts (the snapshot's metre grid and frame are its own).
const Rgb8 kChartGridRgb{225, 225, 225};
const Rgb8 kChartAxisRgb{90, 90, 90};
// Between the plot and the legend panel.
constexpr int kPanelGapPx = 28;
// Smallest plot width and height a figure accepts.
constexpr int kMinPlotPx = 64;

// The rules of IsValid the options of all three figures have: width_px and
// height_px in [1, 8192], margin_px not negative, text_scale in [1, 8].
bool FigureSizeIsValid(int width_px, int height_px, int margin_px, int text_scale, std::string* why);
// The rule of a line or marker width `name`: positive and finite.
bool WidthIsValid(const std::string& name, double width_px, std::string* why);

// Pixel rectangle [x0, x1) x [y0, y1).
struct Box {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  double width() const { return x1 - x0; }
  double height() const { return y1 - y0; }
};

// Plot and legend panel (right of the plot, the same rows) of a figure.
struct FigureFrame {
  Box plot;
  Box panel;
};

// Everything the frame leaves room for around the plot.
struct FrameSpec {
  int width_px = 0;
  int height_px = 0;
  int margin_px = 0;
  int text_scale = 1;
  bool has_title = false;
  // Widest tick label left of the plot.
  int y_tick_label_width_px = 0;
  int panel_width_px = 0;
};

// The frame of a chart from its 'options' (width_px, height_px, margin_px,
// text_scale, title) and what its axis and legend need.
template <class Options>
FrameSpec ChartFrameSpec(const Options& options, int y_tick_label_width_px, int panel_width_px) {
  FrameSpec spec;
  spec.width_px = options.width_px;
  spec.height_px = options.height_px;
  spec.margin_px = options.margin_px;
  spec.text_scale = options.text_scale;
  spec.has_title = !options.title.empty();
  spec.y_tick_label_width_px = y_tick_label_width_px;
  spec.panel_width_px = panel_width_px;
  return spec;
}

// Title (if any) and the y axis name above the plot, tick labels left of it, tick
// labels and the x axis name below it, the panel right of it; corners rounded to
// whole pixels. Throws std::invalid_argument, prefixed with 'caller', when the
// plot would be narrower or lower than kMinPlotPx.
FigureFrame LayOutFrame(const FrameSpec& spec, const char* caller);

// A value axis from 'bottom' (0, or below for signed values) up to 'top' in
// steps of 'step', a round value (1, 2, 5 x 10^k); both ends are whole steps.
struct ValueAxis {
  double step = 0.1;
  double top = 0.1;
  double bottom = 0.0;
};

// About five steps from 0, with a little headroom above 'max_value' (>= 0).
ValueAxis RoundedValueAxis(double max_value);

// About five steps over 'min_value' <= 0 <= 'max_value', with a little room
// beyond either end; from 0 as RoundedValueAxis when 'min_value' is 0.
ValueAxis RoundedValueRange(double min_value, double max_value);

// Row of value 'v' on 'axis' over 'plot' (bottom row axis.bottom, top row
// axis.top): floor(plot.y1 - plot.height() / (axis.top - axis.bottom) * (v - axis.bottom)).
double ValueRow(const ValueAxis& axis, const Box& plot, double v);

// Horizontal grid lines (none at the bottom, where the x axis runs) and tick
// labels of 'axis' over 'plot', each at its ValueRow.
void DrawValueGrid(const ValueAxis& axis, const Box& plot, int text_scale, Canvas* canvas);

// First of 'width_px' whole pixels centred on 'centre_px'; they include the pixel
// that holds 'centre_px' (a reference line's rows or columns).
double FirstPixelOfLine(double centre_px, int width_px);

// 'label' right-aligned 4 font pixels left of the plot, centred on row 'y_px'.
void DrawYTickLabel(const std::string& label, const Box& plot, double y_px, int text_scale,
                    Canvas* canvas);

// Tick labels under the plot, left to right: each centred on its column, skipped
// when it would come within 3 font pixels of the previous one.
class XTickLabels {
 public:
  XTickLabels(const Box& plot, int text_scale) : plot_(plot), scale_(text_scale) {}
  // True if 'label' was drawn.
  bool Draw(double x_px, const std::string& label, Canvas* canvas);

 private:
  Box plot_;
  int scale_;
  double last_right_px_ = -std::numeric_limits<double>::infinity();
};

// A tick mark one pixel wide below the plot at column 'x_px'.
void DrawXTickMark(double x_px, const Box& plot, int text_scale, Canvas* canvas);

// The y axis one column left of the plot and the x axis on its bottom row.
void DrawLeftAndBottomAxes(const Box& plot, Canvas* canvas);

// 'x_name' centred under the tick labels; 'y_name' from column 'y_name_left_px'
// in the row above the plot that LayOutFrame leaves for it.
void DrawAxisNames(const Box& plot, const std::string& x_name, const std::string& y_name,
                   double y_name_left_px, int text_scale, Canvas* canvas);

// Left edge of 'text' at 'scale' centred over the plot.
double CentredLeftPx(const Box& plot, const std::string& text, int scale);

// Labels use 'text_scale', the title one more.
inline int TitleScale(int text_scale) { return text_scale + 1; }

// The title centred over the plot at row 'top_px', but never left of 'min_left_px'
// (a title wider than the plot would otherwise run off the image).
void DrawTitle(const std::string& title, const Box& plot, double top_px, double min_left_px,
               int text_scale, Canvas* canvas);

// The charts' legend swatches and the gap between their rows, in font pixels
// (the snapshot's legend is its own).
constexpr int kChartLegendSwatchPx = 36;
constexpr int kChartLegendRowGapFontPx = 4;

// Legend rows down the panel: a swatch 'swatch_width_px' wide and as high as the
// glyphs, then the label 4 font pixels right of it.
class LegendColumn {
 public:
  LegendColumn(double left_px, double top_px, int swatch_width_px, int text_scale,
               int row_gap_font_px);
  // Width of a row with 'label'.
  static int RowWidthPx(const std::string& label, int swatch_width_px, int text_scale);
  // Lets 'draw_swatch' fill the swatch box, draws 'label' after it, and moves one
  // row (text line plus the row gap) down.
  void AddRow(const std::string& label, const std::function<void(const Box& swatch)>& draw_swatch,
              Canvas* canvas);
  // Top of the next row.
  double top_px() const { return top_px_; }

 private:
  double left_px_;
  double top_px_;
  int swatch_width_px_;
  int scale_;
  int row_gap_font_px_;
};

// The figure: 'canvas' drawn offscreen over 'background_rgb', in pixels with y down.
Image RenderCanvas(const Canvas& canvas, int width_px, int height_px, Rgb8 background_rgb);

}  // namespace internal

}  // namespace wb
