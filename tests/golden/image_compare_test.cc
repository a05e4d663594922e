// CompareImages: tolerance, budget, size mismatch and the diff image.

#include "golden/image_compare.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace wb {
namespace {

constexpr int kWidth = 16;
constexpr int kHeight = 10;

// A gradient, so faded pixels differ from place to place.
Image MakeImage() {
  Image image;
  image.width = kWidth;
  image.height = kHeight;
  for (int row = 0; row < kHeight; ++row) {
    for (int column = 0; column < kWidth; ++column) {
      image.rgba.insert(image.rgba.end(), {static_cast<uint8_t>(10 * column),
                                           static_cast<uint8_t>(20 * row), 100, 255});
    }
  }
  return image;
}

bool InBlock(int column, int row) { return column >= 3 && column < 7 && row >= 2 && row < 5; }

// Adds 'delta' to the red channel of the 4 x 3 block at (3, 2).
Image WithBlockChanged(int delta) {
  Image image = MakeImage();
  for (int row = 0; row < kHeight; ++row) {
    for (int column = 0; column < kWidth; ++column) {
      if (InBlock(column, row)) image.rgba[(row * kWidth + column) * 4] += delta;
    }
  }
  return image;
}

bool IsMagenta(const Image& image, int column, int row) {
  const uint8_t* p = &image.rgba[(row * image.width + column) * 4];
  return p[0] == 255 && p[1] == 0 && p[2] == 255 && p[3] == 255;
}

TEST(CompareImages, IdenticalImagesPass) {
  const ImageCompareResult result = CompareImages(MakeImage(), MakeImage());
  EXPECT_TRUE(result.passed) << result.summary;
  EXPECT_FALSE(result.size_mismatch);
  EXPECT_EQ(result.differing_pixels, 0);
  EXPECT_EQ(result.max_channel_difference, 0);
}

TEST(CompareImages, ABlockChangedBeyondToleranceFails) {
  ImageCompareOptions options;
  options.channel_tolerance = 3;
  const ImageCompareResult result = CompareImages(MakeImage(), WithBlockChanged(50), options);
  EXPECT_FALSE(result.passed);
  EXPECT_EQ(result.differing_pixels, 12);
  EXPECT_EQ(result.max_channel_difference, 50);
  EXPECT_NE(result.summary.find("12 of 160"), std::string::npos) << result.summary;
}

TEST(CompareImages, ChangesWithinTolerancePass) {
  ImageCompareOptions options;
  options.channel_tolerance = 3;
  const ImageCompareResult within = CompareImages(MakeImage(), WithBlockChanged(3), options);
  EXPECT_TRUE(within.passed) << within.summary;
  EXPECT_EQ(within.differing_pixels, 0);
  EXPECT_EQ(within.max_channel_difference, 3);
  const ImageCompareResult beyond = CompareImages(MakeImage(), WithBlockChanged(4), options);
  EXPECT_FALSE(beyond.passed);
  EXPECT_EQ(beyond.differing_pixels, 12);
}

TEST(CompareImages, ABudgetOfDifferingPixelsIsAllowed) {
  ImageCompareOptions options;
  options.max_differing_pixels = 12;
  EXPECT_TRUE(CompareImages(MakeImage(), WithBlockChanged(50), options).passed);
  options.max_differing_pixels = 11;
  EXPECT_FALSE(CompareImages(MakeImage(), WithBlockChanged(50), options).passed);
}

TEST(CompareImages, AlphaCountsLikeAnyChannel) {
  Image actual = MakeImage();
  actual.rgba[3] = 0;
  const ImageCompareResult result = CompareImages(MakeImage(), actual);
  EXPECT_FALSE(result.passed);
  EXPECT_EQ(result.differing_pixels, 1);
  EXPECT_EQ(result.max_channel_difference, 255);
}

TEST(CompareImages, DiffImageMarksExactlyTheChangedPixelsOnTheFadedExpectedImage) {
  const Image expected = MakeImage();
  const ImageCompareResult result = CompareImages(expected, WithBlockChanged(50));
  ASSERT_EQ(result.diff.width, kWidth);
  ASSERT_EQ(result.diff.height, kHeight);
  ASSERT_EQ(result.diff.rgba.size(), expected.rgba.size());
  for (int row = 0; row < kHeight; ++row) {
    for (int column = 0; column < kWidth; ++column) {
      EXPECT_EQ(IsMagenta(result.diff, column, row), InBlock(column, row)) << column << ", " << row;
      if (InBlock(column, row)) continue;
      // Faded: a quarter of the contrast against white, opaque.
      const size_t i = (row * kWidth + column) * 4;
      for (size_t c = 0; c < 3; ++c) {
        EXPECT_EQ(result.diff.rgba[i + c], 255 - (255 - expected.rgba[i + c]) / 4);
      }
      EXPECT_EQ(result.diff.rgba[i + 3], 255);
    }
  }
}

TEST(CompareImages, SizeMismatchIsAClearFailure) {
  Image smaller = MakeImage();
  smaller.height = kHeight - 1;
  smaller.rgba.resize(static_cast<size_t>(kWidth) * (kHeight - 1) * 4);
  const ImageCompareResult result = CompareImages(MakeImage(), smaller);
  EXPECT_FALSE(result.passed);
  EXPECT_TRUE(result.size_mismatch);
  EXPECT_TRUE(result.diff.rgba.empty());
  EXPECT_NE(result.summary.find("size mismatch: expected 16 x 10 px, actual 16 x 9 px"),
            std::string::npos)
      << result.summary;
}

TEST(CompareImages, RejectsInconsistentImagesAndOptions) {
  Image broken = MakeImage();
  broken.rgba.pop_back();
  EXPECT_THROW(CompareImages(MakeImage(), broken), std::invalid_argument);
  ImageCompareOptions options;
  options.channel_tolerance = -1;
  EXPECT_THROW(CompareImages(MakeImage(), MakeImage(), options), std::invalid_argument);
}

}  // namespace
}  // namespace wb
