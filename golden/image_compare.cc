#include "golden/image_compare.h"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>

#include "common/fields.h"
#include "common/option_rules.h"

namespace wb {
namespace {

void ThrowUnlessConsistent(const char* which, const Image& image) {
  if (image.width < 0 || image.height < 0 ||
      image.rgba.size() !=
          static_cast<size_t>(image.width) * static_cast<size_t>(image.height) * 4) {
    throw std::invalid_argument(std::string("CompareImages: '") + which + "' is " +
                                std::to_string(image.width) + " x " + std::to_string(image.height) +
                                " px with " + std::to_string(image.rgba.size()) + " bytes");
  }
}

std::string SizeText(const Image& image) {
  return std::to_string(image.width) + " x " + std::to_string(image.height);
}

}  // namespace

bool ImageCompareOptions::IsValid(std::string* why) const {
  return RequireIn(channel_tolerance, 0, 255, "[0, 255]", "channel_tolerance", why) &&
         RequireNotNegative(max_differing_pixels, "max_differing_pixels", why);
}

ImageCompareResult CompareImages(const Image& expected, const Image& actual,
                                 const ImageCompareOptions& options) {
  std::string error;
  if (!options.IsValid(&error)) throw std::invalid_argument("CompareImages: " + error);
  ThrowUnlessConsistent("expected", expected);
  ThrowUnlessConsistent("actual", actual);

  ImageCompareResult result;
  if (expected.width != actual.width || expected.height != actual.height) {
    result.size_mismatch = true;
    result.summary =
        "size mismatch: expected " + SizeText(expected) + " px, actual " + SizeText(actual) + " px";
    return result;
  }

  result.diff.width = expected.width;
  result.diff.height = expected.height;
  result.diff.rgba.resize(expected.rgba.size());
  for (size_t i = 0; i < expected.rgba.size(); i += 4) {
    int pixel_max = 0;
    for (size_t c = 0; c < 4; ++c) {
      pixel_max =
          std::max(pixel_max, std::abs(int{expected.rgba[i + c]} - int{actual.rgba[i + c]}));
    }
    result.max_channel_difference = std::max(result.max_channel_difference, pixel_max);
    uint8_t* out = &result.diff.rgba[i];
    if (pixel_max > options.channel_tolerance) {
      ++result.differing_pixels;
      out[0] = 255;
      out[1] = 0;
      out[2] = 255;
    } else {
      // Towards white, so magenta stands out on any content.
      for (size_t c = 0; c < 3; ++c)
        out[c] = static_cast<uint8_t>(255 - (255 - expected.rgba[i + c]) / 4);
    }
    out[3] = 255;
  }
  result.passed = result.differing_pixels <= options.max_differing_pixels;
  const int64_t total = int64_t{expected.width} * expected.height;
  result.summary = std::to_string(result.differing_pixels) + " of " + std::to_string(total) +
                   " pixels differ by more than " + std::to_string(options.channel_tolerance) +
                   " (max " + std::to_string(result.max_channel_difference) + ", budget " +
                   std::to_string(options.max_differing_pixels) + ")";
  return result;
}

}  // namespace wb
