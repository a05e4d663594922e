// The OSMesa backend of renderer.h: a compatibility-profile context on Mesa
// llvmpipe rendering into a client buffer [mesa: GL/osmesa.h]. Fixed
// function pipeline and client-side vertex arrays keep it shader-free.

#include <GL/osmesa.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "golden/renderer.h"

namespace wb {
namespace {

constexpr int kMaxSidePx = 8192;

std::string GlString(GLenum name) {
  const GLubyte* value = glGetString(name);
  return value != nullptr ? reinterpret_cast<const char*>(value) : "";
}

void ThrowOnGlError(const char* what) {
  const GLenum error = glGetError();
  if (error != GL_NO_ERROR) {
    char message[96];
    std::snprintf(message, sizeof message, "OSMesa renderer: GL error 0x%04x in %s", error, what);
    throw std::runtime_error(message);
  }
}

struct ContextDeleter {
  void operator()(osmesa_context* context) const { OSMesaDestroyContext(context); }
};

class OsmesaRenderer final : public Renderer {
 public:
  OsmesaRenderer(int width_px, int height_px) : width_(width_px), height_(height_px) {
    if (width_px < 1 || height_px < 1 || width_px > kMaxSidePx || height_px > kMaxSidePx) {
      throw std::invalid_argument("CreateOffscreenRenderer: size " + std::to_string(width_px) +
                                  " x " + std::to_string(height_px) + " px outside 1.." +
                                  std::to_string(kMaxSidePx));
    }
    // Mesa reads these when it creates its screen, i.e. at the first context.
    setenv("LP_NUM_THREADS", "1", 1);
    setenv("GALLIUM_DRIVER", "llvmpipe", 1);
    // No depth, stencil or accumulation buffer: 2-D scenes drawn in painter's order.
    // clang-format off
    const int attributes[] = {OSMESA_FORMAT,       OSMESA_RGBA,
                              OSMESA_DEPTH_BITS,   0,
                              OSMESA_STENCIL_BITS, 0,
                              OSMESA_ACCUM_BITS,   0,
                              OSMESA_PROFILE,      OSMESA_COMPAT_PROFILE,
                              0};
    // clang-format on
    context_.reset(OSMesaCreateContextAttribs(attributes, nullptr));
    if (context_ == nullptr) {
      throw std::runtime_error(
          "CreateOffscreenRenderer: OSMesaCreateContextAttribs failed (RGBA, compatibility "
          "profile, GALLIUM_DRIVER=llvmpipe); is Mesa's libOSMesa with llvmpipe installed?");
    }
    // uint32_t storage: OSMesa needs a 4-byte aligned buffer.
    buffer_.assign(static_cast<size_t>(width_) * static_cast<size_t>(height_), 0u);
    MakeCurrent();
    info_.renderer = GlString(GL_RENDERER);
    info_.version = GlString(GL_VERSION);
    // Pin every state that could make pixels driver- or history-dependent.
    glDisable(GL_BLEND);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glDisable(GL_DITHER);
    glDisable(GL_MULTISAMPLE);
    glDisable(GL_POLYGON_SMOOTH);
    glDisable(GL_LIGHTING);
    glDisable(GL_TEXTURE_2D);
    glShadeModel(GL_FLAT);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glViewport(0, 0, width_, height_);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    ThrowOnGlError("context setup");
  }

  OsmesaRenderer(const OsmesaRenderer&) = delete;
  OsmesaRenderer& operator=(const OsmesaRenderer&) = delete;

  int width() const override { return width_; }
  int height() const override { return height_; }
  const RendererInfo& info() const override { return info_; }

  void Clear(const Rgb8& rgb) override {
    MakeCurrent();
    glClearColor(rgb[0] / 255.0f, rgb[1] / 255.0f, rgb[2] / 255.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    ThrowOnGlError("Clear");
  }

  void DrawTriangles(const std::vector<Triangle>& triangles, const OrthoView& view) override {
    if (triangles.empty()) return;
    MakeCurrent();
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(view.left, view.right, view.bottom, view.top, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    // Positions cast to float once here, after all geometry was computed in double.
    std::vector<float> positions;
    std::vector<uint8_t> colours;
    positions.reserve(triangles.size() * 6);
    colours.reserve(triangles.size() * 12);
    for (const Triangle& triangle : triangles) {
      for (const Eigen::Vector2d& vertex : triangle.vertices) {
        positions.push_back(static_cast<float>(vertex.x()));
        positions.push_back(static_cast<float>(vertex.y()));
        colours.insert(colours.end(), {triangle.rgb[0], triangle.rgb[1], triangle.rgb[2], 255});
      }
    }
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, positions.data());
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, colours.data());
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(triangles.size() * 3));
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
    // The arrays are client memory: finish before they go out of scope.
    glFinish();
    ThrowOnGlError("DrawTriangles");
  }

  Image ReadPixels() override {
    MakeCurrent();
    glFinish();
    const size_t row_bytes = static_cast<size_t>(width_) * 4;
    std::vector<uint8_t> bottom_up(row_bytes * static_cast<size_t>(height_));
    glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, bottom_up.data());
    ThrowOnGlError("ReadPixels");
    // GL row 0 is the bottom row; Image wants the top row first.
    Image image;
    image.width = width_;
    image.height = height_;
    image.rgba.resize(bottom_up.size());
    for (int row = 0; row < height_; ++row) {
      const uint8_t* source = bottom_up.data() + static_cast<size_t>(height_ - 1 - row) * row_bytes;
      std::copy(source, source + row_bytes,
                image.rgba.begin() + static_cast<ptrdiff_t>(row * row_bytes));
    }
    return image;
  }

 private:
  // OSMesa's current context is per thread; re-bind so several renderers can coexist.
  void MakeCurrent() {
    if (!OSMesaMakeCurrent(context_.get(), buffer_.data(), GL_UNSIGNED_BYTE, width_, height_)) {
      throw std::runtime_error("OSMesa renderer: OSMesaMakeCurrent failed for " +
                               std::to_string(width_) + " x " + std::to_string(height_) + " px");
    }
  }

  int width_;
  int height_;
  std::unique_ptr<osmesa_context, ContextDeleter> context_;
  std::vector<uint32_t> buffer_;
  RendererInfo info_;
};

}  // namespace

std::unique_ptr<Renderer> CreateOffscreenRenderer(int width_px, int height_px) {
  return std::make_unique<OsmesaRenderer>(width_px, height_px);
}

}  // namespace wb
