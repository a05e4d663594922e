// WritePng / ReadPng: exact round trip, atomic write, expansion of other PNG
// formats to RGBA8, and errors that name the file.

#include "golden/png_io.h"

#include <gtest/gtest.h>
#include <png.h>
#include <unistd.h>
#include <zlib.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace wb {
namespace {

std::string TempPath(const std::string& name) {
  return ::testing::TempDir() + "wb_png_io_" + std::to_string(getpid()) + "_" + name;
}

// Every byte value in every channel, alpha included.
Image MakeImage(int width, int height) {
  Image image;
  image.width = width;
  image.height = height;
  for (int i = 0; i < width * height; ++i) {
    image.rgba.insert(image.rgba.end(),
                      {static_cast<uint8_t>(i), static_cast<uint8_t>(7 * i + 3),
                       static_cast<uint8_t>(255 - i), static_cast<uint8_t>(31 * i)});
  }
  return image;
}

// Writes a PNG of any colour type and bit depth with libpng; 'rows' are raw
// PNG rows. Test helper only, so errors abort via libpng's default handler.
void WriteRawPng(const std::string& path, int width, int height, int colour_type, int bit_depth,
                 const std::vector<std::vector<uint8_t>>& rows,
                 const std::vector<png_color>& palette = {},
                 const std::vector<png_byte>& palette_alpha = {}) {
  FILE* file = std::fopen(path.c_str(), "wb");
  ASSERT_NE(file, nullptr);
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  png_init_io(png, file);
  png_set_IHDR(png, info, width, height, bit_depth, colour_type, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  if (!palette.empty()) png_set_PLTE(png, info, palette.data(), static_cast<int>(palette.size()));
  if (!palette_alpha.empty()) {
    png_set_tRNS(png, info, palette_alpha.data(), static_cast<int>(palette_alpha.size()), nullptr);
  }
  png_write_info(png, info);
  for (const std::vector<uint8_t>& row : rows) png_write_row(png, row.data());
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  std::fclose(file);
}

std::vector<uint8_t> Pixel(const Image& image, int column, int row) {
  const auto begin = image.rgba.begin() + (row * image.width + column) * 4;
  return {begin, begin + 4};
}

void ExpectThrowsNaming(const std::string& path, const std::string& reason) {
  try {
    ReadPng(path);
    FAIL() << "ReadPng(" << path << ") did not throw";
  } catch (const std::runtime_error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(path), std::string::npos) << message;
    EXPECT_NE(message.find(reason), std::string::npos) << message;
  }
}

TEST(Png, WriteThenReadRoundTripsExactly) {
  const std::string path = TempPath("round_trip.png");
  const Image image = MakeImage(37, 23);
  WritePng(path, image);
  const Image read = ReadPng(path);
  EXPECT_EQ(read.width, 37);
  EXPECT_EQ(read.height, 23);
  EXPECT_EQ(read.rgba, image.rgba);
  std::remove(path.c_str());
}

TEST(Png, WriteReplacesTheFileAndLeavesNoTemporary) {
  const std::string directory = TempPath("atomic");
  std::filesystem::create_directories(directory);
  const std::string path = directory + "/image.png";
  WritePng(path, MakeImage(3, 2));
  WritePng(path, MakeImage(5, 4));
  EXPECT_EQ(ReadPng(path).width, 5);
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(directory)) {
    ++files;
    EXPECT_EQ(entry.path().filename(), "image.png");
  }
  EXPECT_EQ(files, 1);
  std::filesystem::remove_all(directory);
}

TEST(Png, WriteRejectsInconsistentImagesAndNamesAnUnwritablePath) {
  Image broken = MakeImage(4, 4);
  broken.rgba.pop_back();
  EXPECT_THROW(WritePng(TempPath("broken.png"), broken), std::invalid_argument);
  const std::string path = TempPath("no_such_folder") + "/image.png";
  try {
    WritePng(path, MakeImage(2, 2));
    FAIL() << "WritePng did not throw";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

TEST(Png, ReadsGreyscaleAs8BitRgbaWithOpaqueAlpha) {
  const std::string path = TempPath("grey.png");
  WriteRawPng(path, 3, 1, PNG_COLOR_TYPE_GRAY, 8, {{0, 128, 255}});
  const Image image = ReadPng(path);
  ASSERT_EQ(image.width, 3);
  EXPECT_EQ(Pixel(image, 0, 0), (std::vector<uint8_t>{0, 0, 0, 255}));
  EXPECT_EQ(Pixel(image, 1, 0), (std::vector<uint8_t>{128, 128, 128, 255}));
  EXPECT_EQ(Pixel(image, 2, 0), (std::vector<uint8_t>{255, 255, 255, 255}));
  std::remove(path.c_str());
}

TEST(Png, ReadsSixteenBitRgbScaledTo8Bits) {
  const std::string path = TempPath("rgb16.png");
  // Big-endian 16-bit samples: 0xffff, 0x8080, 0x0000.
  WriteRawPng(path, 1, 1, PNG_COLOR_TYPE_RGB, 16, {{0xff, 0xff, 0x80, 0x80, 0x00, 0x00}});
  EXPECT_EQ(Pixel(ReadPng(path), 0, 0), (std::vector<uint8_t>{255, 128, 0, 255}));
  std::remove(path.c_str());
}

TEST(Png, ReadsPaletteWithTransparencyAsRgba) {
  const std::string path = TempPath("palette.png");
  const std::vector<png_color> palette = {{10, 20, 30}, {200, 100, 50}};
  // 1-bit indices 0, 1 packed into the top bits of one byte.
  WriteRawPng(path, 2, 1, PNG_COLOR_TYPE_PALETTE, 1, {{0b01000000}}, palette, {0});
  const Image image = ReadPng(path);
  EXPECT_EQ(Pixel(image, 0, 0), (std::vector<uint8_t>{10, 20, 30, 0}));
  EXPECT_EQ(Pixel(image, 1, 0), (std::vector<uint8_t>{200, 100, 50, 255}));
  std::remove(path.c_str());
}

TEST(Png, ReadingANonPngThrowsNamingTheFile) {
  const std::string path = TempPath("not_a_png.png");
  std::ofstream(path) << "this is a text file, not an image\n";
  ExpectThrowsNaming(path, "not a PNG");
  const std::string empty = TempPath("empty.png");
  std::ofstream(empty).close();
  ExpectThrowsNaming(empty, "not a PNG");
  std::remove(path.c_str());
  std::remove(empty.c_str());
}

TEST(Png, ReadingATruncatedPngThrowsNamingTheFile) {
  const std::string path = TempPath("truncated.png");
  WritePng(path, MakeImage(64, 64));
  const auto size = std::filesystem::file_size(path);
  // Cut inside the image data, and inside the header.
  std::filesystem::resize_file(path, size / 2);
  ExpectThrowsNaming(path, "truncated or corrupt");
  std::filesystem::resize_file(path, 20);
  ExpectThrowsNaming(path, "bad PNG header");
  std::remove(path.c_str());
}

TEST(Png, ReadingAMissingFileThrowsNamingIt) {
  ExpectThrowsNaming(TempPath("does_not_exist.png"), "No such file");
}

// A valid signature, an IHDR claiming 100000 x 100000 px (10 Gpx): rejected
// and an empty IDAT: rejected before any pixel memory is allocated.
TEST(Png, ReadingAbsurdDimensionsThrowsBeforeAllocating) {
  const std::string path = TempPath("huge.png");
  std::vector<uint8_t> bytes = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  const auto be32 = [&bytes](uint32_t v) {
    bytes.insert(bytes.end(), {static_cast<uint8_t>(v >> 24), static_cast<uint8_t>(v >> 16),
                               static_cast<uint8_t>(v >> 8), static_cast<uint8_t>(v)});
  };
  be32(13);
  const size_t chunk_type = bytes.size();
  bytes.insert(bytes.end(), {'I', 'H', 'D', 'R'});
  be32(100000);
  be32(100000);
  bytes.insert(bytes.end(), {8, 6, 0, 0, 0});  // 8-bit RGBA, deflate, no filter, no interlace
  be32(static_cast<uint32_t>(crc32(0, bytes.data() + chunk_type, 17)));
  // An empty IDAT ends png_read_info's header scan.
  be32(0);
  bytes.insert(bytes.end(), {'I', 'D', 'A', 'T'});
  be32(static_cast<uint32_t>(crc32(0, reinterpret_cast<const Bytef*>("IDAT"), 4)));
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()),
             static_cast<std::streamsize>(bytes.size()));
  ExpectThrowsNaming(path, "larger than the limit");
  std::remove(path.c_str());
}

}  // namespace
}  // namespace wb
