#pragma once

// The RGBA8 image every part of golden/ exchanges: rendered snapshots, PNG files,
// comparison inputs and diff images.

#include <array>
#include <cstdint>
#include <vector>

namespace wb {

// An opaque colour, 8 bits per channel (r, g, b).
using Rgb8 = std::array<uint8_t, 3>;

// 'rgba' holds width * height * 4 bytes, row-major, top row first, RGBA order.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> rgba;
};

}  // namespace wb
