#pragma once

// Snapshot figures of a map and trajectories, in the style of the thesis figures:
// map points coloured by height (low orange/red -> high green/blue) with a colour
// bar, paths overlaid in their colours, a metre grid, a scale bar, a legend and a
// title. Plain-data input; rendered offscreen (renderer.h).

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "golden/image.h"

namespace wb {

struct SnapshotScene {
  // Map points in the world frame, metres.
  std::vector<Eigen::Vector3d> map_points_m;
  struct Path {
    std::string label;  // legend text
    std::array<uint8_t, 3> rgb{0, 0, 0};
    std::vector<Eigen::Vector3d> points_m;  // world frame, in order
  };
  std::vector<Path> paths;  // drawn in order, later ones on top
  std::string title;
};

struct SnapshotOptions {
  enum class View {
    kTop,   // looking down: x right, y up
    kSide,  // looking along +y: x right, z up
  };
  enum class SizeUnit { kPixels, kMetres };

  View view = View::kTop;
  int width_px = 1200;
  int height_px = 800;
  // Free border around everything.
  int margin_px = 24;
  // Side of the square drawn for each map point, in 'point_size_unit'.
  double point_size = 4.0;
  SizeUnit point_size_unit = SizeUnit::kPixels;
  double path_width_px = 3.0;
  Rgb8 background_rgb{255, 255, 255};
  // Font pixels per screen pixel for labels (the title uses one more).
  int text_scale = 2;

  // False, with the rule broken in *why (when why is not null), if a value is out of range.
  bool IsValid(std::string* why) const;
};

// Where a snapshot puts the world: pixel = (origin_px.x + scale * u,
// origin_px.y - scale * v) with (u, v) = (x, y) for the top view and (x, z) for
// the side view; the same scale on both axes. Pixel (c, r) covers [c, c+1) x [r, r+1).
struct SnapshotView {
  double pixels_per_metre = 1.0;
  Eigen::Vector2d origin_px = Eigen::Vector2d::Zero();
  SnapshotOptions::View view = SnapshotOptions::View::kTop;
  Eigen::Vector2d ToPixel(const Eigen::Vector3d& p_m) const;
};

// The view RenderSnapshot uses for 'scene': the bounds of all map points and path
// points, padded a little, fitted into the plot area and centred.
// Throws std::invalid_argument for invalid options or a non-finite point.
SnapshotView ComputeSnapshotView(const SnapshotScene& scene, const SnapshotOptions& options);

// Colour of relative height 't' in [0, 1] (clamped): 0 red, 0.33 orange,
// 0.67 green, 1 blue, linear between. The map's ramp spans [min z, max z].
Rgb8 HeightColour(double t);

// Renders 'scene' into a options.width_px x options.height_px image (top row
// first). Same inputs, same pixels on the same Mesa/CPU. Throws
// std::invalid_argument for invalid options or a non-finite point,
// std::runtime_error if the renderer fails.
Image RenderSnapshot(const SnapshotScene& scene, const SnapshotOptions& options = {});

}  // namespace wb
