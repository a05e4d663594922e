// Backend-independent parts of renderer.h.

#include "golden/renderer.h"

namespace wb {

OrthoView PixelView(int width_px, int height_px) {
  OrthoView view;
  view.left = 0.0;
  view.right = width_px;
  view.bottom = height_px;
  view.top = 0.0;
  return view;
}

const RendererInfo& OffscreenRendererInfo() {
  static const RendererInfo info = CreateOffscreenRenderer(1, 1)->info();
  return info;
}

}  // namespace wb
