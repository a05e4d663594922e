// The real-robot lab of [thesis: sec. 3.2.3]: "the environment that was used in
// the simulator was approximately recreated in real life" on the same
// 11.80 m x 7.20 m, with bricks for the bottom whiskers and four foam walls
// (one shorter) and four large blocks for the side whiskers. The thesis gives
// the sizes and the wall and block counts, but neither the brick count nor any
// position (its Figure 13, a top view, is not in our copy). Our choice, docs/tracks.md "The lab
// arena": a brick wherever ThesisArenaLayout has a box (the recreated
// environment), laid across the track (0.25 m wide, under the 0.454 m gap
// between the screws, 0.065 m under the 0.20 m chassis bottom); foam walls
// beside the long straights and blocks beside the short ones and the bottom
// straight, their near face 0.47 m from the centre line as the simulated walls.

#include "physics/arena.h"

#include <cmath>

namespace wb {

ArenaLayout LabArenaLayout() {
  using K = ObstacleKind;
  constexpr double kAcross = M_PI / 2.0;  // obstacle x axis along world y
  constexpr double kNearFace_m = 0.47;    // from the track centre line, as the simulated arena's walls
  const double foam_off_m = kNearFace_m + ObstacleSize(K::kFoamWall112x10x40).y() / 2;
  const Eigen::Vector3d block = ObstacleSize(K::kBlock19_5x18_5x48_5);
  ArenaLayout layout;
  layout.name = "lab";
  layout.obstacles = {
      // Bricks across the track, where the simulated arena has its boxes.
      {K::kBrick25x12x6_5, 1.2, 0.0, kAcross},  // loop, top straight (y = 0)
      {K::kBrick25x12x6_5, 2.6, 0.0, kAcross},
      {K::kBrick25x12x6_5, 5.5, -1.75, 0.0},    // loop, right straight (x = 5.5)
      {K::kBrick25x12x6_5, 3.4, -3.5, kAcross},  // loop, bottom straight (y = -3.5)
      {K::kBrick25x12x6_5, 2.2, -3.5, kAcross},
      {K::kBrick25x12x6_5, 1.0, -3.5, kAcross},
      {K::kBrick25x12x6_5, 1.6, 1.02, kAcross},  // line (y = 1.02)
      {K::kBrick25x12x6_5, 2.8, 1.02, kAcross},
      {K::kBrick25x12x6_5, -1.4, 1.02, kAcross},
      {K::kBrick25x12x6_5, -2.7, 1.02, kAcross},
      // Foam walls along the long straights, clear of the corners.
      {K::kFoamWall112x10x40, -1.0, 1.02 + foam_off_m, 0.0},  // left of the line
      {K::kFoamWall104x10x40, 2.2, 1.02 + foam_off_m, 0.0},   // left of the line
      {K::kFoamWall112x10x40, 2.0, -foam_off_m, 0.0},         // inside the loop's top straight
      {K::kFoamWall112x10x40, 2.2, -3.5 - foam_off_m, 0.0},   // outside the loop's bottom straight
      // Blocks beside the short straights, the bottom straight and the line.
      {K::kBlock19_5x18_5x48_5, 5.5 + kNearFace_m + block.x() / 2, -1.75, 0.0},  // outside the right straight
      {K::kBlock19_5x18_5x48_5, -1.0 + kNearFace_m + block.x() / 2, -2.0, 0.0},  // inside the left straight
      {K::kBlock19_5x18_5x48_5, 3.0, -3.5 + kNearFace_m + block.y() / 2, 0.0},   // inside the bottom straight
      {K::kBlock19_5x18_5x48_5, 0.8, 1.02 + kNearFace_m + block.y() / 2, 0.0},   // left of the line
  };
  return layout;
}

}  // namespace wb
