#pragma once

// Offscreen rasteriser of opaque, flat-coloured 2-D triangles into an RGBA8
// framebuffer. Everything golden/ draws (points, paths, text) is tessellated into
// triangles on the CPU first: GL lines, point sprites, multisampling and blending
// rasterise differently between drivers (measured on Mesa 22.3.6, golden/README.md), triangles do not.
//
// The interface hides the backend: today OSMesa on Mesa llvmpipe
// (osmesa_renderer.cc); OSMesa is gone from Mesa 25.1, and an EGL-surfaceless
// backend can replace it behind CreateOffscreenRenderer without touching callers.

#include <Eigen/Core>
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "golden/image.h"

namespace wb {

// One triangle of a single colour; vertices in view units (see OrthoView).
struct Triangle {
  std::array<Eigen::Vector2d, 3> vertices;
  Rgb8 rgb{0, 0, 0};
};

// Orthographic projection: the rectangle [left, right] x [bottom, top] in view
// units fills the framebuffer, 'left' at the left edge, 'top' at the top row.
// PixelView gives view units = pixels with y down: vertex (x, y) lands on pixel
// column x, image row y, and an axis-aligned rectangle with integer corners
// covers exactly the pixels inside it.
struct OrthoView {
  double left = 0.0;
  double right = 1.0;
  double bottom = 0.0;
  double top = 1.0;
};
OrthoView PixelView(int width_px, int height_px);

// GL_RENDERER and GL_VERSION of a backend, recorded beside each golden image:
// another Mesa, LLVM or CPU feature set may move a few pixels by 1-3 LSB.
struct RendererInfo {
  std::string renderer;  // e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
  std::string version;   // e.g. "4.5 (Compatibility Profile) Mesa 22.3.6"
};

class Renderer {
 public:
  virtual ~Renderer() = default;

  virtual int width() const = 0;
  virtual int height() const = 0;
  virtual const RendererInfo& info() const = 0;

  // Fills the whole framebuffer with 'rgb' (alpha 255).
  virtual void Clear(const Rgb8& rgb) = 0;
  // Draws 'triangles' opaque, in the given order (later ones on top), no depth
  // test, no blending, no anti-aliasing. Throws std::runtime_error on a GL error.
  virtual void DrawTriangles(const std::vector<Triangle>& triangles, const OrthoView& view) = 0;
  // The framebuffer, top row first.
  virtual Image ReadPixels() = 0;
};

// The default backend (OSMesa) for a 'width_px' x 'height_px' framebuffer (1 to
// 8192 each). Before the first context it sets LP_NUM_THREADS=1 and
// GALLIUM_DRIVER=llvmpipe in the process environment (overwriting): llvmpipe is
// the driver the goldens are made with, and one thread keeps ctest -j2 from
// oversubscribing two cores (pixels do not depend on the thread count).
// Throws std::invalid_argument for a bad size, std::runtime_error if no context
// can be created.
std::unique_ptr<Renderer> CreateOffscreenRenderer(int width_px, int height_px);

// RendererInfo of the default backend, from a 1 x 1 context created once per
// process. Throws like CreateOffscreenRenderer.
const RendererInfo& OffscreenRendererInfo();

}  // namespace wb
