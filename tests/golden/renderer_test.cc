// The OSMesa backend behind renderer.h: pinned driver, exact coverage of
// pixel-aligned rectangles, top row first, projection and painter's order.

#include "golden/renderer.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <stdexcept>
#include <string>

namespace wb {
namespace {

const Rgb8 kWhite{255, 255, 255};
const Rgb8 kRed{200, 10, 20};
const Rgb8 kBlue{10, 20, 200};

Rgb8 PixelAt(const Image& image, int column, int row) {
  const size_t i = (static_cast<size_t>(row) * image.width + column) * 4;
  return {image.rgba[i], image.rgba[i + 1], image.rgba[i + 2]};
}

void AddRect(double x0, double y0, double x1, double y1, const Rgb8& rgb,
             std::vector<Triangle>* triangles) {
  triangles->push_back(
      {{Eigen::Vector2d(x0, y0), Eigen::Vector2d(x1, y0), Eigen::Vector2d(x1, y1)}, rgb});
  triangles->push_back(
      {{Eigen::Vector2d(x0, y0), Eigen::Vector2d(x1, y1), Eigen::Vector2d(x0, y1)}, rgb});
}

TEST(Renderer, RunsOnLlvmpipeWithOneThreadAndReportsItsStrings) {
  const std::unique_ptr<Renderer> renderer = CreateOffscreenRenderer(4, 4);
  EXPECT_NE(renderer->info().renderer.find("llvmpipe"), std::string::npos)
      << renderer->info().renderer;
  EXPECT_NE(renderer->info().version.find("Mesa"), std::string::npos) << renderer->info().version;
  EXPECT_STREQ(std::getenv("LP_NUM_THREADS"), "1");
  EXPECT_STREQ(std::getenv("GALLIUM_DRIVER"), "llvmpipe");
  EXPECT_EQ(OffscreenRendererInfo().renderer, renderer->info().renderer);
  EXPECT_EQ(OffscreenRendererInfo().version, renderer->info().version);
}

TEST(Renderer, ClearFillsEveryPixelOpaque) {
  const std::unique_ptr<Renderer> renderer = CreateOffscreenRenderer(5, 3);
  renderer->Clear({12, 34, 56});
  const Image image = renderer->ReadPixels();
  ASSERT_EQ(image.width, 5);
  ASSERT_EQ(image.height, 3);
  ASSERT_EQ(image.rgba.size(), 5u * 3u * 4u);
  for (size_t i = 0; i < image.rgba.size(); i += 4) {
    EXPECT_EQ(image.rgba[i], 12);
    EXPECT_EQ(image.rgba[i + 1], 34);
    EXPECT_EQ(image.rgba[i + 2], 56);
    EXPECT_EQ(image.rgba[i + 3], 255);
  }
}

// Rows 1-2 near the top, not rows 3-4 near the bottom: ReadPixels flips GL's
// bottom-up rows.
TEST(Renderer, PixelAlignedRectangleCoversExactlyItsPixelsTopRowFirst) {
  const std::unique_ptr<Renderer> renderer = CreateOffscreenRenderer(8, 6);
  renderer->Clear(kWhite);
  std::vector<Triangle> triangles;
  AddRect(2, 1, 5, 3, kRed, &triangles);
  renderer->DrawTriangles(triangles, PixelView(8, 6));
  const Image image = renderer->ReadPixels();
  for (int row = 0; row < 6; ++row) {
    for (int column = 0; column < 8; ++column) {
      const bool inside = column >= 2 && column < 5 && row >= 1 && row < 3;
      EXPECT_EQ(PixelAt(image, column, row), inside ? kRed : kWhite) << column << ", " << row;
    }
  }
}

TEST(Renderer, OrthoViewMapsTopOfTheViewToTheTopRow) {
  const std::unique_ptr<Renderer> renderer = CreateOffscreenRenderer(10, 10);
  renderer->Clear(kWhite);
  std::vector<Triangle> triangles;
  AddRect(-1.0, 0.0, 1.0, 1.0, kBlue, &triangles);  // the upper half, y in [0, 1]
  OrthoView view;
  view.left = -1.0;
  view.right = 1.0;
  view.bottom = -1.0;
  view.top = 1.0;
  renderer->DrawTriangles(triangles, view);
  const Image image = renderer->ReadPixels();
  for (int row = 0; row < 10; ++row) {
    EXPECT_EQ(PixelAt(image, 3, row), row < 5 ? kBlue : kWhite) << row;
  }
}

TEST(Renderer, LaterTrianglesDrawOverEarlierOnes) {
  const std::unique_ptr<Renderer> renderer = CreateOffscreenRenderer(6, 6);
  renderer->Clear(kWhite);
  std::vector<Triangle> triangles;
  AddRect(0, 0, 4, 4, kRed, &triangles);
  AddRect(2, 2, 6, 6, kBlue, &triangles);
  renderer->DrawTriangles(triangles, PixelView(6, 6));
  const Image image = renderer->ReadPixels();
  EXPECT_EQ(PixelAt(image, 1, 1), kRed);
  EXPECT_EQ(PixelAt(image, 3, 3), kBlue);
  EXPECT_EQ(PixelAt(image, 5, 5), kBlue);
}

TEST(Renderer, TwoRenderersKeepTheirOwnFramebuffers) {
  const std::unique_ptr<Renderer> a = CreateOffscreenRenderer(4, 4);
  const std::unique_ptr<Renderer> b = CreateOffscreenRenderer(4, 4);
  a->Clear(kRed);
  b->Clear(kBlue);
  EXPECT_EQ(PixelAt(a->ReadPixels(), 0, 0), kRed);
  EXPECT_EQ(PixelAt(b->ReadPixels(), 0, 0), kBlue);
}

TEST(Renderer, RejectsBadSizes) {
  EXPECT_THROW(CreateOffscreenRenderer(0, 10), std::invalid_argument);
  EXPECT_THROW(CreateOffscreenRenderer(10, -1), std::invalid_argument);
  EXPECT_THROW(CreateOffscreenRenderer(100000, 10), std::invalid_argument);
}

}  // namespace
}  // namespace wb
