#include "golden/strip_chart.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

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

constexpr const char* kCaller = "RenderStripChart";
// From the last dot's centre to the whisker, in dot diameters: clear of the dot.
constexpr double kWhiskerGapDiameters = 1.2;

struct Layout {
  internal::FigureFrame frame;
  internal::ValueAxis y_axis;
  size_t groups = 0;
  size_t most_values = 0;  // of any group
};

bool HasInterval(const StripGroup& group) {
  return !std::isnan(group.interval_low) || !std::isnan(group.interval_high);
}

void CheckGroup(const StripGroup& group) {
  const std::string name = std::string(kCaller) + ": group '" + group.label + "' ";
  if (group.values.empty()) throw std::invalid_argument(name + "has no values");
  for (const double value : group.values) {
    if (!std::isfinite(value)) throw std::invalid_argument(name + "has a value that is not finite");
  }
  if (!std::isfinite(group.mean)) throw std::invalid_argument(name + "has a mean that is not finite");
  if (HasInterval(group) && !(std::isfinite(group.interval_low) && std::isfinite(group.interval_high) &&
                              group.interval_low <= group.interval_high)) {
    throw std::invalid_argument(name + "needs an interval of finite low <= high, or NaN for none");
  }
}

Layout ComputeLayout(const std::vector<StripGroup>& groups, const StripChartOptions& options) {
  ThrowUnlessValid(kCaller, options);
  if (groups.empty()) throw std::invalid_argument(std::string(kCaller) + ": no groups");
  Layout layout;
  layout.groups = groups.size();
  double low = 0.0, high = 0.0;  // 0 stays in view: the odometry line
  for (const StripGroup& group : groups) {
    CheckGroup(group);
    std::vector<double> shown = group.values;
    shown.push_back(group.mean);
    if (HasInterval(group)) shown.insert(shown.end(), {group.interval_low, group.interval_high});
    low = std::min(low, *std::min_element(shown.begin(), shown.end()));
    high = std::max(high, *std::max_element(shown.begin(), shown.end()));
    layout.most_values = std::max(layout.most_values, group.values.size());
  }
  layout.y_axis = internal::RoundedValueRange(low, high);
  const int s = options.text_scale;
  int panel_w = 0;
  for (const std::string* label : {&options.zero_label, &options.dot_label, &options.summary_label}) {
    panel_w = std::max(panel_w, internal::LegendColumn::RowWidthPx(*label, kChartLegendSwatchPx, s));
  }
  const int tick_label_w = std::max(TextWidthPx(FormatTick(layout.y_axis.top, layout.y_axis.step), s),
                                    TextWidthPx(FormatTick(layout.y_axis.bottom, layout.y_axis.step), s));
  layout.frame = internal::LayOutFrame(internal::ChartFrameSpec(options, tick_label_w, panel_w), kCaller);
  return layout;
}

StripChartView ViewOf(const Layout& layout, const StripChartOptions& options) {
  const Box& plot = layout.frame.plot;
  StripChartView view;
  view.px_per_group = plot.width() / static_cast<double>(layout.groups);
  view.px_per_value = plot.height() / (layout.y_axis.top - layout.y_axis.bottom);
  view.origin_px = {plot.x0 + 0.5 * view.px_per_group, plot.y1 + view.px_per_value * layout.y_axis.bottom};
  const double gaps = static_cast<double>(std::max<size_t>(layout.most_values, 2) - 1);
  view.dot_spacing_px = std::min(options.dot_spacing_px, 0.5 * view.px_per_group / gaps);
  // The dots and the whisker centred on the group, so its label is under both.
  const double dots_span_px = view.dot_spacing_px * static_cast<double>(layout.most_values - 1);
  const double gap_px = kWhiskerGapDiameters * options.dot_diameter_px;
  view.dot_shift_px = 0.5 * gap_px;
  view.whisker_shift_px = 0.5 * (dots_span_px + gap_px);
  return view;
}

// The bar at row 'mean_y' from column 'left_x' to the whisker's caps, and the
// whisker at column 'whisker_x' from row 'high_y' to 'low_y' (NaN: none), capped
// one dot wide at both ends.
void DrawBarAndWhisker(double left_x, double whisker_x, double mean_y, double low_y, double high_y,
                       const StripChartOptions& options, Canvas* canvas) {
  const int w = options.summary_line_width_px;
  const double cap_half_px = 0.5 * options.dot_diameter_px;
  const double bar_y = FirstPixelOfLine(mean_y, w);
  canvas->FillRect(std::round(left_x), bar_y, std::round(whisker_x + cap_half_px), bar_y + w, options.summary_rgb);
  if (std::isnan(low_y)) return;
  const double x = FirstPixelOfLine(whisker_x, w);
  const double top = FirstPixelOfLine(high_y, w);
  const double bottom = FirstPixelOfLine(low_y, w) + w;
  canvas->FillRect(x, top, x + w, bottom, options.summary_rgb);
  for (const double cap_y : {top, bottom - w}) {
    canvas->FillRect(std::round(whisker_x - cap_half_px), cap_y, std::round(whisker_x + cap_half_px), cap_y + w,
                     options.summary_rgb);
  }
}

void DrawGroups(const std::vector<StripGroup>& groups, const StripChartView& view,
                const StripChartOptions& options, Canvas* canvas) {
  const double r = 0.5 * options.dot_diameter_px;
  for (size_t k = 0; k < groups.size(); ++k) {
    const StripGroup& group = groups[k];
    const int g = static_cast<int>(k);
    const size_t n = group.values.size();
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const bool interval = HasInterval(group);
    // Bar first, so the dots on it stay whole.
    DrawBarAndWhisker(view.DotPixel(g, 0, n, 0.0).x() - r, view.WhiskerX(g), view.ToPixel(g, group.mean).y(),
                      interval ? view.ToPixel(g, group.interval_low).y() : nan,
                      interval ? view.ToPixel(g, group.interval_high).y() : nan, options, canvas);
    for (size_t i = 0; i < n; ++i) canvas->FillDisk(view.DotPixel(g, i, n, group.values[i]), r, group.rgb);
  }
}

void DrawLegend(const StripChartOptions& options, const Layout& layout, Canvas* canvas) {
  const int s = options.text_scale;
  internal::LegendColumn legend(layout.frame.panel.x0, layout.frame.plot.y0, kChartLegendSwatchPx, s,
                                kChartLegendRowGapFontPx);
  legend.AddRow(options.zero_label, [&](const Box& box) {
    const double y = FirstPixelOfLine(0.5 * (box.y0 + box.y1), options.zero_line_width_px);
    canvas->FillRect(box.x0, y, box.x1, y + options.zero_line_width_px, options.zero_rgb);
  }, canvas);
  legend.AddRow(options.dot_label, [&](const Box& box) {
    canvas->FillDisk({0.5 * (box.x0 + box.x1), 0.5 * (box.y0 + box.y1)}, 0.5 * options.dot_diameter_px,
                     internal::kChartAxisRgb);
  }, canvas);
  legend.AddRow(options.summary_label, [&](const Box& box) {
    // The cap a dot's radius clear of the label.
    DrawBarAndWhisker(box.x0, box.x1 - options.dot_diameter_px, 0.5 * (box.y0 + box.y1), box.y1 - 1,
                      box.y0, options, canvas);
  }, canvas);
}

}  // namespace

bool StripChartOptions::IsValid(std::string* why) const {
  return internal::FigureSizeIsValid(width_px, height_px, margin_px, text_scale, why) &&
         RequireIn(zero_line_width_px, 1, 16, "[1, 16]", "zero_line_width_px", why) &&
         internal::WidthIsValid("dot_diameter_px", dot_diameter_px, why) &&
         internal::WidthIsValid("dot_spacing_px", dot_spacing_px, why) &&
         RequireIn(summary_line_width_px, 1, 16, "[1, 16]", "summary_line_width_px", why);
}

Eigen::Vector2d StripChartView::ToPixel(double group, double value) const {
  return {origin_px.x() + px_per_group * group, origin_px.y() - px_per_value * value};
}

Eigen::Vector2d StripChartView::DotPixel(int group, size_t index, size_t count, double value) const {
  const double from_middle = static_cast<double>(index) - 0.5 * static_cast<double>(count - 1);
  return ToPixel(group, value) + Eigen::Vector2d(from_middle * dot_spacing_px - dot_shift_px, 0.0);
}

double StripChartView::WhiskerX(int group) const { return ToPixel(group, 0.0).x() + whisker_shift_px; }

StripChartView ComputeStripChartView(const std::vector<StripGroup>& groups, const StripChartOptions& options) {
  return ViewOf(ComputeLayout(groups, options), options);
}

Image RenderStripChart(const std::vector<StripGroup>& groups, const StripChartOptions& options) {
  const Layout layout = ComputeLayout(groups, options);
  const Box& plot = layout.frame.plot;
  const StripChartView view = ViewOf(layout, options);
  const int s = options.text_scale;
  Canvas canvas;

  // Back to front: grid, axes, the zero line (over the x axis when no value is
  // negative, so odometry stays visible), then the groups.
  internal::DrawValueGrid(layout.y_axis, plot, s, &canvas);
  internal::DrawLeftAndBottomAxes(plot, &canvas);
  const int zero_w = options.zero_line_width_px;
  const double zero_y = FirstPixelOfLine(view.ToPixel(0.0, 0.0).y(), zero_w);
  canvas.FillRect(plot.x0, zero_y, plot.x1, zero_y + zero_w, options.zero_rgb);
  DrawGroups(groups, view, options, &canvas);
  internal::XTickLabels x_labels(plot, s);
  for (size_t k = 0; k < groups.size(); ++k) {
    const double x = std::floor(view.ToPixel(static_cast<double>(k), 0.0).x());
    if (x_labels.Draw(x, groups[k].label, &canvas)) internal::DrawXTickMark(x, plot, s, &canvas);
  }
  internal::DrawAxisNames(plot, options.x_label, options.y_label, options.margin_px, s, &canvas);
  DrawLegend(options, layout, &canvas);
  if (!options.title.empty()) {
    internal::DrawTitle(options.title, plot, options.margin_px, options.margin_px, s, &canvas);
  }
  return internal::RenderCanvas(canvas, options.width_px, options.height_px, options.background_rgb);
}

}  // namespace wb
