#pragma once

// Synthetic whisker scans for the registration and verification tests.

#include <cstdint>

#include "slam/internal/registration.h"
#include "slam/internal/se2.h"

namespace wb {
namespace internal {

// What whiskers leave on a brick: tips scattered over the top of a
// 0.3 x 0.2 m box 0.1 m high and along its four edges, and (with_wall) a strip
// of a wall face 0.6 m to its side; 'seed' picks the sample (a fixed LCG: the
// source and the target are different samples of the same brick, as on two passes).
inline Cloud BrickCloud(uint32_t seed, bool with_wall = true) {
  uint32_t state = seed;
  auto uniform = [&state](double lo, double hi) {
    state = state * 1664525u + 1013904223u;
    return lo + (hi - lo) * (state >> 8) / static_cast<double>(1u << 24);
  };
  Cloud points;
  for (int i = 0; i < 200; ++i) points.emplace_back(uniform(-0.15, 0.15), uniform(-0.1, 0.1), 0.1);
  for (int i = 0; i < 40; ++i) {
    points.emplace_back(uniform(-0.15, 0.15), -0.1, 0.1);
    points.emplace_back(uniform(-0.15, 0.15), 0.1, 0.1);
    points.emplace_back(-0.15, uniform(-0.1, 0.1), 0.1);
    points.emplace_back(0.15, uniform(-0.1, 0.1), 0.1);
  }
  if (with_wall) {
    for (int i = 0; i < 60; ++i) points.emplace_back(uniform(-0.2, 0.2), 0.6, uniform(0.12, 0.18));
  }
  return points;
}

inline Cloud Moved(const Cloud& points, const Se2& T) {
  Cloud out;
  for (const Eigen::Vector3d& p : points) out.push_back(T * p);
  return out;
}

}  // namespace internal
}  // namespace wb
