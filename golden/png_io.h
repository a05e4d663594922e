#pragma once

// PNG files of RGBA8 images (libpng).

#include <cstdint>
#include <string>

#include "golden/image.h"

namespace wb {

// Largest image ReadPng accepts, checked before allocating: a corrupt or hostile
// header cannot make it allocate gigabytes.
constexpr int64_t kMaxPngPixels = int64_t{64} * 1024 * 1024;

// Writes 'image' as an 8-bit RGBA PNG to '<path>.tmp-<pid>' and renames it onto
// 'path', so a reader never sees a half-written file. Throws std::invalid_argument
// for an inconsistent image, std::runtime_error naming the file otherwise.
void WritePng(const std::string& path, const Image& image);

// Reads any PNG (palette, grey, 1-16 bit, with or without alpha or tRNS,
// interlaced) as RGBA8, top row first; 16-bit channels are scaled to 8 bits and
// images without alpha get 255. Throws std::runtime_error naming the file if it
// cannot be opened, is not a PNG, is truncated or corrupt, or has more than
// kMaxPngPixels pixels.
Image ReadPng(const std::string& path);

}  // namespace wb
