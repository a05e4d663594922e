#pragma once

// Collects the triangles of a 2-D figure in pixel coordinates (x right, y down,
// PixelView): rectangles, disks, thick polylines and bitmap text, all tessellated
// here in double so the renderer only ever sees triangles.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "golden/renderer.h"

namespace wb {
namespace internal {

class Canvas {
 public:
  void FillTriangle(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                    const Rgb8& rgb);
  // Axis-aligned rectangle [x0, x1) x [y0, y1); with integer corners it covers
  // exactly those pixels.
  void FillRect(double x0, double y0, double x1, double y1, const Rgb8& rgb);
  // Regular polygon approximating a disk; more sides for larger radii.
  void FillDisk(const Eigen::Vector2d& center, double radius_px, const Rgb8& rgb);
  // Convex polygon given by its corners in order (a triangle fan).
  void FillConvex(const std::vector<Eigen::Vector2d>& corners, const Rgb8& rgb);
  // Quad of 'width_px' around the segment a-b (no caps).
  void FillSegment(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double width_px,
                   const Rgb8& rgb);
  // Connected segments of 'width_px' with round joins and caps. Points closer
  // than half a pixel to the last kept one are skipped (they change nothing but
  // the triangle count).
  void FillPolyline(const std::vector<Eigen::Vector2d>& points, double width_px, const Rgb8& rgb);
  // 'text' in the 5 x 7 font, 'scale' pixels per font pixel, top-left corner at
  // (x_px, y_px) rounded to whole pixels so glyphs stay crisp.
  void DrawText(double x_px, double y_px, int scale, const std::string& text, const Rgb8& rgb);

  const std::vector<Triangle>& triangles() const { return triangles_; }

 private:
  std::vector<Triangle> triangles_;
};

// Smallest of 1, 2, 5 x 10^k that is >= 'minimum' (> 0).
double NiceStepAtLeast(double minimum);

// Largest of 1, 2, 5 x 10^k that is <= 'maximum' (> 0).
double NiceStepAtMost(double maximum);

// 'value' with as many decimals as 'step' needs (step 0.5 -> "1.5", step 2 -> "4");
// never "-0".
std::string FormatTick(double value, double step);

}  // namespace internal
}  // namespace wb
