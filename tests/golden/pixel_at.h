#pragma once

// The colour of one pixel of a rendered figure, for the chart tests.

#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/Core>

#include "golden/image.h"

namespace wb {

// The pixel that holds 'p_px' (pixel (c, r) covers [c, c+1) x [r, r+1)); a
// point outside the image fails the test and reads as {1, 2, 3}.
inline Rgb8 PixelAt(const Image& image, const Eigen::Vector2d& p_px) {
  const int column = static_cast<int>(std::floor(p_px.x()));
  const int row = static_cast<int>(std::floor(p_px.y()));
  if (column < 0 || column >= image.width || row < 0 || row >= image.height) {
    ADD_FAILURE() << "pixel " << p_px.transpose() << " lies outside the image";
    return {1, 2, 3};
  }
  const size_t i = (static_cast<size_t>(row) * image.width + column) * 4;
  return {image.rgba[i], image.rgba[i + 1], image.rgba[i + 2]};
}

}  // namespace wb
