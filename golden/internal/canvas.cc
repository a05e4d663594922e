#include "golden/internal/canvas.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "golden/internal/bitmap_font.h"

namespace wb {
namespace internal {

void Canvas::FillTriangle(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                          const Eigen::Vector2d& c, const Rgb8& rgb) {
  Triangle triangle;
  triangle.vertices = {a, b, c};
  triangle.rgb = rgb;
  triangles_.push_back(triangle);
}

void Canvas::FillRect(double x0, double y0, double x1, double y1, const Rgb8& rgb) {
  FillTriangle({x0, y0}, {x1, y0}, {x1, y1}, rgb);
  FillTriangle({x0, y0}, {x1, y1}, {x0, y1}, rgb);
}

void Canvas::FillConvex(const std::vector<Eigen::Vector2d>& corners, const Rgb8& rgb) {
  for (size_t i = 2; i < corners.size(); ++i)
    FillTriangle(corners[0], corners[i - 1], corners[i], rgb);
}

void Canvas::FillDisk(const Eigen::Vector2d& center, double radius_px, const Rgb8& rgb) {
  const int sides = std::clamp(static_cast<int>(std::ceil(radius_px * 3.0)), 8, 48);
  std::vector<Eigen::Vector2d> corners;
  corners.reserve(sides);
  for (int k = 0; k < sides; ++k) {
    const double angle = 2.0 * M_PI * k / sides;
    corners.push_back(center + radius_px * Eigen::Vector2d(std::cos(angle), std::sin(angle)));
  }
  FillConvex(corners, rgb);
}

void Canvas::FillSegment(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double width_px,
                         const Rgb8& rgb) {
  const Eigen::Vector2d along = b - a;
  const double length = along.norm();
  if (!(length > 0.0)) return;
  const Eigen::Vector2d normal = Eigen::Vector2d(-along.y(), along.x()) * (0.5 * width_px / length);
  FillConvex({a + normal, b + normal, b - normal, a - normal}, rgb);
}

void Canvas::FillPolyline(const std::vector<Eigen::Vector2d>& points, double width_px,
                          const Rgb8& rgb) {
  std::vector<Eigen::Vector2d> kept;
  for (const Eigen::Vector2d& point : points) {
    if (kept.empty() || (point - kept.back()).norm() >= 0.5) kept.push_back(point);
  }
  if (!points.empty() && kept.size() > 1 && kept.back() != points.back())
    kept.back() = points.back();
  for (size_t i = 1; i < kept.size(); ++i) FillSegment(kept[i - 1], kept[i], width_px, rgb);
  for (const Eigen::Vector2d& point : kept) FillDisk(point, 0.5 * width_px, rgb);
}

void Canvas::DrawText(double x_px, double y_px, int scale, const std::string& text,
                      const Rgb8& rgb) {
  const double left = std::round(x_px);
  const double top = std::round(y_px);
  for (size_t i = 0; i < text.size(); ++i) {
    const Glyph& glyph = GlyphFor(text[i]);
    const double glyph_left = left + static_cast<double>(i) * kGlyphAdvance * scale;
    const double glyph_top = top + GlyphDescent(text[i]) * scale;
    for (int row = 0; row < kGlyphRows; ++row) {
      // One quad per horizontal run of set bits.
      int column = 0;
      while (column < kGlyphColumns) {
        const auto bit = [&](int c) { return (glyph[row] >> (kGlyphColumns - 1 - c)) & 1; };
        if (!bit(column)) {
          ++column;
          continue;
        }
        int end = column;
        while (end < kGlyphColumns && bit(end)) ++end;
        FillRect(glyph_left + column * scale, glyph_top + row * scale, glyph_left + end * scale,
                 glyph_top + (row + 1) * scale, rgb);
        column = end;
      }
    }
  }
}

double NiceStepAtLeast(double minimum) {
  const double decade = std::pow(10.0, std::floor(std::log10(minimum)));
  for (const double factor : {1.0, 2.0, 5.0, 10.0}) {
    // The small slack keeps e.g. 0.2 from rounding up to 0.5.
    if (factor * decade >= minimum * (1.0 - 1e-9)) return factor * decade;
  }
  return 10.0 * decade;
}

double NiceStepAtMost(double maximum) {
  const double decade = std::pow(10.0, std::floor(std::log10(maximum)));
  for (const double factor : {10.0, 5.0, 2.0}) {
    if (factor * decade <= maximum * (1.0 + 1e-9)) return factor * decade;
  }
  return decade;
}

std::string FormatTick(double value, double step) {
  const int decimals = std::max(0, -static_cast<int>(std::floor(std::log10(step) + 1e-9)));
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  std::string result = text;
  if (result.find_first_not_of("-0.") == std::string::npos && result[0] == '-') result.erase(0, 1);
  return result;
}

}  // namespace internal
}  // namespace wb
