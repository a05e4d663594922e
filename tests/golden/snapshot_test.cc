// RenderSnapshot: deterministic pixels, paths where the view puts them, map points
// coloured by height along the ramp, top and side views.

#include "golden/snapshot.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace wb {
namespace {

const Rgb8 kPathRgb{150, 0, 170};

Rgb8 PixelAt(const Image& image, const Eigen::Vector2d& p_px) {
  const int column = static_cast<int>(std::floor(p_px.x()));
  const int row = static_cast<int>(std::floor(p_px.y()));
  EXPECT_TRUE(column >= 0 && column < image.width && row >= 0 && row < image.height)
      << p_px.transpose();
  const size_t i = (static_cast<size_t>(row) * image.width + column) * 4;
  return {image.rgba[i], image.rgba[i + 1], image.rgba[i + 2]};
}

// Map points from y = 0 to 3 m, so y = 0 is near the bottom of the plot, not
// its centre: a flipped vertical axis would put the path elsewhere.
SnapshotScene MakeScene() {
  SnapshotScene scene;
  scene.title = "Test scene 1";
  for (int i = 0; i <= 40; ++i) {
    const double x = -2.0 + 0.1 * i;
    scene.map_points_m.emplace_back(x, 3.0, 1.0);  // high, far side
    scene.map_points_m.emplace_back(x, 2.0, 0.0);  // low
    scene.map_points_m.emplace_back(x, 1.0, 0.5);  // middle
  }
  SnapshotScene::Path path{"along y = 0", kPathRgb, {}};
  for (int i = 0; i <= 40; ++i) path.points_m.emplace_back(-2.0 + 0.1 * i, 0.0, 0.2);
  scene.paths.push_back(path);
  return scene;
}

SnapshotOptions SmallOptions() {
  SnapshotOptions options;
  options.width_px = 480;
  options.height_px = 360;
  options.point_size = 7.0;
  options.path_width_px = 5.0;
  return options;
}

TEST(Snapshot, TwoRendersOfTheSameSceneArePixelIdentical) {
  const Image first = RenderSnapshot(MakeScene(), SmallOptions());
  const Image second = RenderSnapshot(MakeScene(), SmallOptions());
  ASSERT_EQ(first.width, 480);
  ASSERT_EQ(first.height, 360);
  EXPECT_EQ(first.rgba, second.rgba);
}

TEST(Snapshot, PathAlongYZeroShowsItsColourAtTheRowOfYZero) {
  const SnapshotScene scene = MakeScene();
  const SnapshotOptions options = SmallOptions();
  const Image image = RenderSnapshot(scene, options);
  const SnapshotView view = ComputeSnapshotView(scene, options);
  for (const double x : {-1.5, 0.05, 1.5}) {  // on and between path points
    const Eigen::Vector2d on_path = view.ToPixel({x, 0.0, 0.0});
    EXPECT_EQ(PixelAt(image, on_path), kPathRgb) << "x = " << x;
    // 6 px off the 5 px wide path it is gone.
    EXPECT_NE(PixelAt(image, on_path + Eigen::Vector2d(0, 6)), kPathRgb) << "x = " << x;
    EXPECT_NE(PixelAt(image, on_path - Eigen::Vector2d(0, 6)), kPathRgb) << "x = " << x;
  }
  // y = 0 is the lowest data: it lies in the lower part of the image.
  EXPECT_GT(view.ToPixel({0.0, 0.0, 0.0}).y(), 0.6 * options.height_px);
}

TEST(Snapshot, MapPointsAreColouredByHeightAlongTheRamp) {
  const SnapshotScene scene = MakeScene();
  const SnapshotOptions options = SmallOptions();
  const Image image = RenderSnapshot(scene, options);
  const SnapshotView view = ComputeSnapshotView(scene, options);
  // Point 20 of each row is at x = 0.
  const Rgb8 low = PixelAt(image, view.ToPixel(scene.map_points_m[3 * 20 + 1]));
  const Rgb8 middle = PixelAt(image, view.ToPixel(scene.map_points_m[3 * 20 + 2]));
  const Rgb8 high = PixelAt(image, view.ToPixel(scene.map_points_m[3 * 20]));
  EXPECT_EQ(low, HeightColour(0.0));
  EXPECT_EQ(middle, HeightColour(0.5));
  EXPECT_EQ(high, HeightColour(1.0));
  // Low is red/orange, high is blue/green.
  EXPECT_GT(low[0], low[2] + 100);
  EXPECT_GT(std::max(high[1], high[2]), high[0] + 100);
}

TEST(Snapshot, HeightRampRunsFromRedThroughOrangeAndGreenToBlue) {
  const Rgb8 red = HeightColour(0.0);
  const Rgb8 orange = HeightColour(1.0 / 3.0);
  const Rgb8 green = HeightColour(2.0 / 3.0);
  const Rgb8 blue = HeightColour(1.0);
  EXPECT_GT(red[0], red[1] + 100);
  EXPECT_GT(orange[0], orange[2] + 100);
  EXPECT_GT(orange[1], red[1]);
  EXPECT_GT(green[1], green[0] + 80);
  EXPECT_GT(blue[2], blue[0] + 100);
  EXPECT_EQ(HeightColour(-1.0), red);  // clamped
  EXPECT_EQ(HeightColour(2.0), blue);
}

TEST(Snapshot, SideViewShowsHeightOnTheVerticalAxis) {
  SnapshotScene scene;
  for (int i = 0; i <= 20; ++i) {
    scene.map_points_m.emplace_back(-1.0 + 0.1 * i, 0.5, 0.0);
    scene.map_points_m.emplace_back(-1.0 + 0.1 * i, 0.5, 2.0);
  }
  SnapshotScene::Path path{"z = 0.5", kPathRgb, {{-1.0, 0.0, 0.5}, {1.0, 0.0, 0.5}}};
  scene.paths.push_back(path);
  SnapshotOptions options = SmallOptions();
  options.view = SnapshotOptions::View::kSide;
  const Image image = RenderSnapshot(scene, options);
  const SnapshotView view = ComputeSnapshotView(scene, options);
  EXPECT_EQ(PixelAt(image, view.ToPixel({0.05, 0.0, 0.5})), kPathRgb);
  EXPECT_EQ(PixelAt(image, view.ToPixel(scene.map_points_m[2 * 10 + 1])), HeightColour(1.0));
  EXPECT_EQ(PixelAt(image, view.ToPixel(scene.map_points_m[2 * 10])), HeightColour(0.0));
  // z = 2 is above z = 0 in the image.
  EXPECT_LT(view.ToPixel({0, 0, 2.0}).y(), view.ToPixel({0, 0, 0.0}).y());
}

TEST(Snapshot, PointSizeInMetresScalesWithTheView) {
  SnapshotScene scene;
  scene.map_points_m = {{0.0, 0.0, 0.0}, {4.0, 3.0, 1.0}};
  SnapshotOptions options = SmallOptions();
  options.point_size = 0.4;
  options.point_size_unit = SnapshotOptions::SizeUnit::kMetres;
  const Image image = RenderSnapshot(scene, options);
  const SnapshotView view = ComputeSnapshotView(scene, options);
  // The square spans +-0.2 m around the point.
  EXPECT_EQ(PixelAt(image, view.ToPixel({0.15, 0.15, 0.0})), HeightColour(0.0));
  EXPECT_NE(PixelAt(image, view.ToPixel({0.25, 0.0, 0.0})), HeightColour(0.0));
}

TEST(Snapshot, ViewFitsAllPointsWithEqualScaleInsideTheImage) {
  SnapshotScene scene;
  scene.map_points_m = {{-10.0, -1.0, 0.0}, {30.0, 1.0, 0.0}};
  const SnapshotOptions options = SmallOptions();
  const SnapshotView view = ComputeSnapshotView(scene, options);
  for (const Eigen::Vector3d& p : scene.map_points_m) {
    const Eigen::Vector2d q = view.ToPixel(p);
    EXPECT_GT(q.x(), 0.0);
    EXPECT_LT(q.x(), options.width_px);
    EXPECT_GT(q.y(), 0.0);
    EXPECT_LT(q.y(), options.height_px);
  }
  // The 40 m wide scene spans most of the width.
  EXPECT_GT(view.pixels_per_metre * 40.0, 0.4 * options.width_px);
}

TEST(Snapshot, EmptySceneRendersBackground) {
  const Image image = RenderSnapshot(SnapshotScene{}, SmallOptions());
  EXPECT_EQ(PixelAt(image, {1.0, 1.0}), (Rgb8{255, 255, 255}));
}

TEST(Snapshot, RejectsInvalidOptionsAndNonFinitePoints) {
  SnapshotOptions options = SmallOptions();
  options.path_width_px = 0.0;
  EXPECT_THROW(RenderSnapshot(MakeScene(), options), std::invalid_argument);
  options = SmallOptions();
  options.width_px = 60;  // no room for a plot
  EXPECT_THROW(RenderSnapshot(MakeScene(), options), std::invalid_argument);
  SnapshotScene scene = MakeScene();
  scene.paths[0].points_m[3].y() = NAN;
  EXPECT_THROW(RenderSnapshot(scene, SmallOptions()), std::invalid_argument);
}

}  // namespace
}  // namespace wb
