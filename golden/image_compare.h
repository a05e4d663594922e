#pragma once

// Comparison of decoded images (never PNG bytes: zlib and libpng versions change
// the encoding, not the pixels) with a per-channel tolerance and a budget of
// differing pixels [open3d: GaussianSplatRender.cpp].

#include <cstdint>
#include <string>

#include "golden/image.h"

namespace wb {

struct ImageCompareOptions {
  // A pixel differs when any channel (R, G, B or A) differs by more than this.
  // 3 absorbs the 1-3 LSB llvmpipe moves across CPU feature sets (measured on Mesa 22.3.6, golden/README.md).
  int channel_tolerance = 3;
  // The comparison passes with at most this many differing pixels.
  int64_t max_differing_pixels = 0;

  // False, with the rule broken in *why (when why is not null), if a value is out of range.
  bool IsValid(std::string* why) const;
};

struct ImageCompareResult {
  bool passed = false;
  bool size_mismatch = false;
  int64_t differing_pixels = 0;
  // Largest channel difference over all pixels, also those within tolerance.
  int max_channel_difference = 0;
  // One line for a test log, e.g. "12 of 307200 pixels differ by more than 3 (max 80)".
  std::string summary;
  // 'expected' faded to a quarter of its contrast, differing pixels in magenta
  // (255, 0, 255); empty on a size mismatch.
  Image diff;
};

// Compares 'actual' against 'expected'. A size mismatch fails (size_mismatch set).
// Throws std::invalid_argument for invalid options or an image whose byte count
// does not match its size.
ImageCompareResult CompareImages(const Image& expected, const Image& actual,
                                 const ImageCompareOptions& options = {});

}  // namespace wb
