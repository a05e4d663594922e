#pragma once

// The test arena: floor, the six obstacle kinds of the thesis, and their layout.
//
// Thesis (shared/seeds/001, section 3.2.1): four box kinds on the ground for the
// bottom whiskers, two wall kinds for the side whiskers; the real field measured
// 11.80 m x 7.20 m (section 3.2.3). The layout below is ours (the thesis gives
// no coordinates): every box lies on a straight of a track, centred on it and
// at most 0.3 m wide across it, so it passes under the body between the screws
// (inner screw gap 0.454 m); walls stand beside straights, their near face
// 0.47 m from the track centre line, within reach of the side whiskers and
// 7 cm clear of the chassis. docs/tracks.md draws the whole arena.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace wb {

class World;

enum class ObstacleKind : int {
  kBox20x20x8 = 1,   // box x 0.2, y 0.2, height 0.08 m
  kBox40x20x10 = 2,  // box x 0.4, y 0.2, height 0.1 m
  kBox30x20x10 = 3,  // box x 0.3, y 0.2, height 0.1 m
  kBox30x40x8 = 4,   // box x 0.3, y 0.4, height 0.08 m
  kWall40x8x30 = 5,  // wall x 0.4, y 0.08, height 0.3 m
  kWall15x20x40 = 6, // wall x 0.15, y 0.2, height 0.4 m
};

// Full size (x, y, height) in metres of an obstacle kind, thesis section 3.2.1.
Eigen::Vector3d ObstacleSize(ObstacleKind kind);
std::string ObstacleName(ObstacleKind kind);

struct Obstacle {
  ObstacleKind kind;
  double x_m;      // centre of the footprint, world frame
  double y_m;
  double yaw_rad;  // rotation of the obstacle's x axis from the world x axis
};

struct FloorOptions {
  // Flat by default. A heightfield of small seeded irregularities when > 0:
  // value noise with this standard deviation (the mine-floor model of
  // physics.md section 9, amplitude chosen per roughness class).
  double roughness_stddev_m = 0.0;
  double cell_size_m = 0.1;  // heightfield spacing (5-10 cm cells, physics.md 9)
  double friction = 0.6;     // floor friction coefficient (concrete-like)
};

struct ArenaLayout {
  // World frame: origin at the common start of the loop tracks, x forward at
  // the start, z up. The arena rectangle in that frame:
  double min_x_m = -4.6, max_x_m = 7.2;  // 11.8 m
  double min_y_m = -5.3, max_y_m = 1.9;  // 7.2 m
  std::vector<Obstacle> obstacles;
  FloorOptions floor;
};

// Our layout of the thesis environment (see the header comment).
ArenaLayout ThesisArenaLayout();

// Adds floor and obstacles (static bodies) to the world. `seed` draws the
// heightfield when the floor is rough; the heightfield data lives in the World.
void BuildArena(World& world, const ArenaLayout& layout, uint64_t seed);


}  // namespace wb
