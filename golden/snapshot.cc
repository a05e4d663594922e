#include "golden/snapshot.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "golden/internal/bitmap_font.h"
#include "golden/internal/canvas.h"
#include "golden/internal/chart_style.h"

namespace wb {
namespace {

using internal::Box;
using internal::Canvas;
using internal::FormatTick;
using internal::kTextRgb;
using internal::NiceStepAtLeast;
using internal::TextWidthPx;

// The metre grid is 222, not the charts' 225 (chart_style.h): the snapshots in
// golden/data have it so.
const Rgb8 kGridRgb{222, 222, 222};
const Rgb8 kFrameRgb{140, 140, 140};
const Rgb8 kScaleBarRgb{0, 0, 0};
constexpr int kLegendSwatchPx = 30;
constexpr int kColourBarWidthPx = 20;
constexpr int kColourBarSlices = 48;

// Plane coordinates (u, v) of a world point in the chosen view.
Eigen::Vector2d ToPlane(const Eigen::Vector3d& p_m, SnapshotOptions::View view) {
  return view == SnapshotOptions::View::kTop ? Eigen::Vector2d(p_m.x(), p_m.y())
                                             : Eigen::Vector2d(p_m.x(), p_m.z());
}

std::string HeightLabel(double z_m) { return FormatTick(z_m, 0.01) + " m"; }

struct Layout {
  internal::FigureFrame frame;  // the panel holds legend, colour bar and scale bar
  double z_min = 0, z_max = 0;
};

void ThrowUnlessValid(const char* function, const SnapshotScene& scene,
                      const SnapshotOptions& options) {
  std::string error;
  if (!options.IsValid(&error)) throw std::invalid_argument(std::string(function) + ": " + error);
  const auto finite = [](const Eigen::Vector3d& p) { return p.allFinite(); };
  if (!std::all_of(scene.map_points_m.begin(), scene.map_points_m.end(), finite)) {
    throw std::invalid_argument(std::string(function) + ": non-finite map point");
  }
  for (const SnapshotScene::Path& path : scene.paths) {
    if (!std::all_of(path.points_m.begin(), path.points_m.end(), finite)) {
      throw std::invalid_argument(std::string(function) + ": non-finite point in path '" +
                                  path.label + "'");
    }
  }
}

Layout ComputeLayout(const SnapshotScene& scene, const SnapshotOptions& options) {
  const int s = options.text_scale;
  Layout layout;

  // Right panel: as wide as its widest line, wide enough for a scale bar.
  int panel_w = 120;
  for (const SnapshotScene::Path& path : scene.paths) {
    // 4 font pixels to spare right of the label.
    panel_w = std::max(panel_w,
                       internal::LegendColumn::RowWidthPx(path.label, kLegendSwatchPx, s) + 4 * s);
  }
  if (!scene.map_points_m.empty()) {
    const auto [lo, hi] = std::minmax_element(
        scene.map_points_m.begin(), scene.map_points_m.end(),
        [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return a.z() < b.z(); });
    layout.z_min = lo->z();
    layout.z_max = hi->z();
    panel_w = std::max(panel_w, TextWidthPx("height z", s));
    panel_w = std::max(panel_w, kColourBarWidthPx + 4 * s +
                                    std::max(TextWidthPx(HeightLabel(layout.z_min), s),
                                             TextWidthPx(HeightLabel(layout.z_max), s)));
  }

  internal::FrameSpec spec;
  spec.width_px = options.width_px;
  spec.height_px = options.height_px;
  spec.margin_px = options.margin_px;
  spec.text_scale = s;
  spec.has_title = !scene.title.empty();
  // Room for tick labels as wide as -99.9.
  spec.y_tick_label_width_px = TextWidthPx("-00.0", s);
  spec.panel_width_px = panel_w;
  layout.frame = internal::LayOutFrame(spec, "RenderSnapshot");
  return layout;
}

SnapshotView FitView(const SnapshotScene& scene, const SnapshotOptions& options, const Box& plot) {
  Eigen::Vector2d lo(INFINITY, INFINITY);
  Eigen::Vector2d hi(-INFINITY, -INFINITY);
  const auto extend = [&](const Eigen::Vector3d& p_m) {
    const Eigen::Vector2d q = ToPlane(p_m, options.view);
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  };
  std::for_each(scene.map_points_m.begin(), scene.map_points_m.end(), extend);
  for (const SnapshotScene::Path& path : scene.paths) {
    std::for_each(path.points_m.begin(), path.points_m.end(), extend);
  }
  if (!(lo.x() <= hi.x())) {  // nothing to show: a 2 m square around the origin
    lo = Eigen::Vector2d(-1.0, -1.0);
    hi = Eigen::Vector2d(1.0, 1.0);
  }
  // 4 % of the larger extent on every side (at least 5 cm), so nothing touches the frame.
  const Eigen::Vector2d extent = hi - lo;
  const double pad = std::max(0.04 * extent.maxCoeff(), 0.05);
  lo -= Eigen::Vector2d::Constant(pad);
  hi += Eigen::Vector2d::Constant(pad);
  const Eigen::Vector2d padded = hi - lo;

  SnapshotView view;
  view.view = options.view;
  view.pixels_per_metre = std::min(plot.width() / padded.x(), plot.height() / padded.y());
  const Eigen::Vector2d centre_m = 0.5 * (lo + hi);
  view.origin_px.x() = 0.5 * (plot.x0 + plot.x1) - view.pixels_per_metre * centre_m.x();
  view.origin_px.y() = 0.5 * (plot.y0 + plot.y1) + view.pixels_per_metre * centre_m.y();
  return view;
}

void DrawGrid(const SnapshotView& view, const Box& plot, int s, const char* vertical_name,
              Canvas* canvas) {
  const double ppm = view.pixels_per_metre;
  // A metre grid unless metres are too small or too large on screen.
  double step = 1.0;
  if (ppm < 32.0 || ppm > 400.0) step = NiceStepAtLeast(60.0 / ppm);
  const double glyph_h = internal::kGlyphRows * s;

  const double u_min = (plot.x0 - view.origin_px.x()) / ppm;
  const double u_max = (plot.x1 - view.origin_px.x()) / ppm;
  internal::XTickLabels x_labels(plot, s);
  for (long k = static_cast<long>(std::ceil(u_min / step)); k * step <= u_max; ++k) {
    const double x = std::floor(view.origin_px.x() + ppm * (k * step));
    if (x < plot.x0 || x >= plot.x1) continue;
    canvas->FillRect(x, plot.y0, x + 1, plot.y1, kGridRgb);
    x_labels.Draw(x, FormatTick(k * step, step), canvas);
  }
  const double v_min = (view.origin_px.y() - plot.y1) / ppm;
  const double v_max = (view.origin_px.y() - plot.y0) / ppm;
  double last_label_top = INFINITY;
  for (long k = static_cast<long>(std::ceil(v_min / step)); k * step <= v_max; ++k) {
    const double y = std::floor(view.origin_px.y() - ppm * (k * step));
    if (y < plot.y0 || y >= plot.y1) continue;
    canvas->FillRect(plot.x0, y, plot.x1, y + 1, kGridRgb);
    const std::string label = FormatTick(k * step, step);
    const double label_top = y - 0.5 * glyph_h;
    if (label_top + glyph_h + 2 * s < last_label_top) {
      internal::DrawYTickLabel(label, plot, y, s, canvas);
      last_label_top = label_top;
    }
  }
  internal::DrawAxisNames(plot, "x [m]", std::string(vertical_name) + " [m]",
                          plot.x0 - 4 * s - TextWidthPx("-0", s), s, canvas);
}

void DrawFrame(const Box& box, const Rgb8& rgb, Canvas* canvas) {
  canvas->FillRect(box.x0 - 1, box.y0 - 1, box.x1 + 1, box.y0, rgb);
  canvas->FillRect(box.x0 - 1, box.y1, box.x1 + 1, box.y1 + 1, rgb);
  canvas->FillRect(box.x0 - 1, box.y0, box.x0, box.y1, rgb);
  canvas->FillRect(box.x1, box.y0, box.x1 + 1, box.y1, rgb);
}

void DrawMapPoints(const SnapshotScene& scene, const SnapshotOptions& options,
                   const SnapshotView& view, const Layout& layout, Canvas* canvas) {
  const std::vector<Eigen::Vector3d>& points = scene.map_points_m;
  // Painter's order, far first: low z first from above, large y first from the side.
  std::vector<size_t> order(points.size());
  std::iota(order.begin(), order.end(), size_t{0});
  const bool top = options.view == SnapshotOptions::View::kTop;
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return top ? points[a].z() < points[b].z() : points[a].y() > points[b].y();
  });
  const double size_px = options.point_size_unit == SnapshotOptions::SizeUnit::kPixels
                             ? options.point_size
                             : options.point_size * view.pixels_per_metre;
  const double half = 0.5 * std::max(size_px, 1.0);
  const double z_range = layout.z_max - layout.z_min;
  for (const size_t i : order) {
    const double t = z_range > 0.0 ? (points[i].z() - layout.z_min) / z_range : 0.5;
    const Eigen::Vector2d p = view.ToPixel(points[i]);
    canvas->FillRect(p.x() - half, p.y() - half, p.x() + half, p.y() + half, HeightColour(t));
  }
}

// Height of the scale bar block at the bottom of the panel: label row and bar.
double ScaleBarHeightPx(int s) { return (internal::kLineHeight + 6) * s; }

// A bar of a round length ("1 m" when it fits) at the bottom of the panel, where
// it never hides data.
void DrawScaleBar(const SnapshotView& view, const Box& panel, int s, Canvas* canvas) {
  const double ppm = view.pixels_per_metre;
  const double max_px = std::min(panel.width(), 240.0);
  double length_m = 1.0;
  if (ppm < 20.0 || ppm > max_px) length_m = internal::NiceStepAtMost(max_px / ppm);
  const double length_px = std::round(length_m * ppm);
  const std::string label = FormatTick(length_m, length_m) + " m";
  const double bar_bottom = std::round(panel.y1);
  const double bar_left = std::round(panel.x0);
  canvas->FillRect(bar_left, bar_bottom - 2 * s, bar_left + length_px, bar_bottom, kScaleBarRgb);
  canvas->FillRect(bar_left, bar_bottom - 5 * s, bar_left + s, bar_bottom, kScaleBarRgb);
  canvas->FillRect(bar_left + length_px - s, bar_bottom - 5 * s, bar_left + length_px, bar_bottom,
                   kScaleBarRgb);
  canvas->DrawText(bar_left + 0.5 * (length_px - TextWidthPx(label, s)),
                   bar_bottom - ScaleBarHeightPx(s), s, label, kTextRgb);
}

void DrawPanel(const SnapshotScene& scene, const SnapshotOptions& options, const Layout& layout,
               Canvas* canvas) {
  const int s = options.text_scale;
  const double line_h = internal::kLineHeight * s;
  const double glyph_h = internal::kGlyphRows * s;
  const Box& panel = layout.frame.panel;
  const double x = panel.x0;
  internal::LegendColumn legend(x, panel.y0, kLegendSwatchPx, s, 2);
  for (const SnapshotScene::Path& path : scene.paths) {
    legend.AddRow(path.label, [&](const Box& swatch) {
      const double mid = 0.5 * (swatch.y0 + swatch.y1);
      canvas->FillSegment({swatch.x0, mid}, {swatch.x1, mid}, std::max(options.path_width_px, 3.0),
                          path.rgb);
    }, canvas);
  }
  double y = legend.top_px();
  if (scene.map_points_m.empty()) return;
  if (!scene.paths.empty()) y += line_h;
  canvas->DrawText(x, y, s, "height z", kTextRgb);
  y += line_h + 2 * s;
  const double bar_h =
      std::min(240.0, panel.y1 - ScaleBarHeightPx(s) - line_h - y - glyph_h);
  if (bar_h < 2 * glyph_h) return;
  // Top of the bar is the highest point.
  for (int k = 0; k < kColourBarSlices; ++k) {
    const double y0 = std::round(y + bar_h * k / kColourBarSlices);
    const double y1 = std::round(y + bar_h * (k + 1) / kColourBarSlices);
    const double t = 1.0 - (k + 0.5) / kColourBarSlices;
    canvas->FillRect(x, y0, x + kColourBarWidthPx, y1, HeightColour(t));
  }
  DrawFrame({x, y, x + kColourBarWidthPx, std::round(y + bar_h)}, kFrameRgb, canvas);
  const double label_x = x + kColourBarWidthPx + 4 * s;
  canvas->DrawText(label_x, y, s, HeightLabel(layout.z_max), kTextRgb);
  canvas->DrawText(label_x, y + bar_h - glyph_h, s, HeightLabel(layout.z_min), kTextRgb);
}

}  // namespace

bool SnapshotOptions::IsValid(std::string* why) const {
  return internal::FigureSizeIsValid(width_px, height_px, margin_px, text_scale, why) &&
         internal::WidthIsValid("point_size", point_size, why) &&
         internal::WidthIsValid("path_width_px", path_width_px, why);
}

Eigen::Vector2d SnapshotView::ToPixel(const Eigen::Vector3d& p_m) const {
  const Eigen::Vector2d q = ToPlane(p_m, view);
  return {origin_px.x() + pixels_per_metre * q.x(), origin_px.y() - pixels_per_metre * q.y()};
}

Rgb8 HeightColour(double t) {
  struct Stop {
    double t;
    double r, g, b;
  };
  static constexpr Stop kStops[] = {
      {0.0, 215, 48, 39}, {1.0 / 3.0, 245, 140, 30}, {2.0 / 3.0, 46, 160, 90}, {1.0, 40, 90, 200}};
  t = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0);
  size_t k = 1;
  while (k + 1 < std::size(kStops) && t > kStops[k].t) ++k;
  const Stop& a = kStops[k - 1];
  const Stop& b = kStops[k];
  const double f = (t - a.t) / (b.t - a.t);
  const auto mix = [f](double x, double y) {
    return static_cast<uint8_t>(std::lround(x + (y - x) * f));
  };
  return {mix(a.r, b.r), mix(a.g, b.g), mix(a.b, b.b)};
}

SnapshotView ComputeSnapshotView(const SnapshotScene& scene, const SnapshotOptions& options) {
  ThrowUnlessValid(__func__, scene, options);
  return FitView(scene, options, ComputeLayout(scene, options).frame.plot);
}

Image RenderSnapshot(const SnapshotScene& scene, const SnapshotOptions& options) {
  ThrowUnlessValid(__func__, scene, options);
  const Layout layout = ComputeLayout(scene, options);
  const Box& plot = layout.frame.plot;
  const SnapshotView view = FitView(scene, options, plot);
  const int s = options.text_scale;
  const bool top = options.view == SnapshotOptions::View::kTop;

  Canvas canvas;
  DrawGrid(view, plot, s, top ? "y" : "z", &canvas);
  DrawFrame(plot, kFrameRgb, &canvas);
  DrawMapPoints(scene, options, view, layout, &canvas);
  for (const SnapshotScene::Path& path : scene.paths) {
    std::vector<Eigen::Vector2d> pixels;
    pixels.reserve(path.points_m.size());
    for (const Eigen::Vector3d& p_m : path.points_m) pixels.push_back(view.ToPixel(p_m));
    canvas.FillPolyline(pixels, options.path_width_px, path.rgb);
  }
  DrawScaleBar(view, layout.frame.panel, s, &canvas);
  DrawPanel(scene, options, layout, &canvas);
  if (!scene.title.empty()) {
    internal::DrawTitle(scene.title, plot, options.margin_px, options.margin_px, s, &canvas);
  }

  return internal::RenderCanvas(canvas, options.width_px, options.height_px, options.background_rgb);
}

}  // namespace wb
