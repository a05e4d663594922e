// libpng reports errors by longjmp. Every function that calls setjmp below is
// C-style: only trivially destructible locals, so a longjmp out of libpng skips
// no destructor; the C++ callers own the memory and turn failures into exceptions.

#include "golden/png_io.h"

#include <png.h>
#include <unistd.h>

#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <vector>

namespace wb {
namespace {

struct ErrorSink {
  char message[256];
};

void OnPngError(png_structp png, png_const_charp message) {
  auto* sink = static_cast<ErrorSink*>(png_get_error_ptr(png));
  std::snprintf(sink->message, sizeof sink->message, "%s", message);
  png_longjmp(png, 1);
}

// Warnings (e.g. a bad CRC in an ancillary chunk) do not affect the pixels.
void OnPngWarning(png_structp, png_const_charp) {}

// On false the reason is in the ErrorSink (OnPngError filled it).
bool EncodeRows(png_structp png, png_infop info, FILE* file, int width, int height,
                const uint8_t* rgba) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_init_io(png, file);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
               PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  const size_t row_bytes = static_cast<size_t>(width) * 4;
  for (int row = 0; row < height; ++row) png_write_row(png, rgba + row * row_bytes);
  png_write_end(png, info);
  return true;
}

// Reads the header and sets up the expansion to RGBA8.
bool DecodeHeader(png_structp png, png_infop info, FILE* file, png_uint_32* width,
                  png_uint_32* height, ErrorSink* sink) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_init_io(png, file);
  png_set_sig_bytes(png, 8);
  png_read_info(png, info);
  *width = png_get_image_width(png, info);
  *height = png_get_image_height(png, info);
  const int colour_type = png_get_color_type(png, info);
  png_set_expand(png);  // palette -> RGB, grey < 8 bit -> 8 bit, tRNS -> alpha
  png_set_scale_16(png);
  if (colour_type == PNG_COLOR_TYPE_GRAY || colour_type == PNG_COLOR_TYPE_GRAY_ALPHA) {
    png_set_gray_to_rgb(png);
  }
  png_set_add_alpha(png, 0xff, PNG_FILLER_AFTER);  // no-op when there is alpha already
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  if (png_get_rowbytes(png, info) != static_cast<size_t>(*width) * 4) {
    std::snprintf(sink->message, sizeof sink->message, "%s", "unexpected row size after expansion");
    return false;
  }
  return true;
}

// On false the reason is in the ErrorSink (OnPngError filled it).
bool DecodeRows(png_structp png, png_infop info, png_bytepp rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_read_image(png, rows);
  png_read_end(png, info);
  return true;
}

std::runtime_error FileError(const char* function, const std::string& path,
                             const std::string& what) {
  return std::runtime_error(std::string(function) + ": " + path + ": " + what);
}

}  // namespace

void WritePng(const std::string& path, const Image& image) {
  if (image.width < 1 || image.height < 1 ||
      image.rgba.size() !=
          static_cast<size_t>(image.width) * static_cast<size_t>(image.height) * 4) {
    throw std::invalid_argument("WritePng: " + path + ": image is " + std::to_string(image.width) +
                                " x " + std::to_string(image.height) + " px with " +
                                std::to_string(image.rgba.size()) + " bytes");
  }
  const std::string temporary = path + ".tmp-" + std::to_string(getpid());
  FILE* file = std::fopen(temporary.c_str(), "wb");
  if (file == nullptr) {
    throw FileError(__func__, path,
                    std::string("cannot create ") + temporary + ": " + std::strerror(errno));
  }
  ErrorSink sink{};
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &sink, OnPngError, OnPngWarning);
  png_infop info = png != nullptr ? png_create_info_struct(png) : nullptr;
  bool ok =
      info != nullptr && EncodeRows(png, info, file, image.width, image.height, image.rgba.data());
  if (info == nullptr) std::snprintf(sink.message, sizeof sink.message, "%s", "out of memory");
  png_destroy_write_struct(&png, &info);
  if (std::fclose(file) != 0 && ok) {
    ok = false;
    std::snprintf(sink.message, sizeof sink.message, "close failed: %s", std::strerror(errno));
  }
  if (ok && std::rename(temporary.c_str(), path.c_str()) != 0) {
    ok = false;
    std::snprintf(sink.message, sizeof sink.message, "rename failed: %s", std::strerror(errno));
  }
  if (!ok) {
    std::remove(temporary.c_str());
    throw FileError(__func__, path, sink.message);
  }
}

Image ReadPng(const std::string& path) {
  FILE* file = std::fopen(path.c_str(), "rb");
  if (file == nullptr) throw FileError(__func__, path, std::strerror(errno));
  png_byte signature[8] = {};
  const size_t signature_bytes = std::fread(signature, 1, sizeof signature, file);
  if (signature_bytes != sizeof signature || png_sig_cmp(signature, 0, sizeof signature) != 0) {
    std::fclose(file);
    throw FileError(__func__, path, "not a PNG file (no PNG signature)");
  }

  ErrorSink sink{};
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &sink, OnPngError, OnPngWarning);
  png_infop info = png != nullptr ? png_create_info_struct(png) : nullptr;
  const auto fail = [&](const std::string& what) {
    png_destroy_read_struct(&png, &info, nullptr);
    std::fclose(file);
    return FileError("ReadPng", path, what);
  };
  if (info == nullptr) throw fail("out of memory");

  png_uint_32 width = 0;
  png_uint_32 height = 0;
  if (!DecodeHeader(png, info, file, &width, &height, &sink)) {
    throw fail(std::string("bad PNG header: ") + sink.message);
  }
  if (width == 0 || height == 0 ||
      static_cast<int64_t>(width) * static_cast<int64_t>(height) > kMaxPngPixels) {
    throw fail(std::to_string(width) + " x " + std::to_string(height) +
               " px is empty or larger than the limit of " + std::to_string(kMaxPngPixels) +
               " pixels");
  }

  Image image;
  image.width = static_cast<int>(width);
  image.height = static_cast<int>(height);
  image.rgba.resize(static_cast<size_t>(width) * height * 4);
  std::vector<png_bytep> rows(height);
  for (png_uint_32 row = 0; row < height; ++row) {
    rows[row] = image.rgba.data() + static_cast<size_t>(row) * width * 4;
  }
  if (!DecodeRows(png, info, rows.data())) {
    throw fail(std::string("truncated or corrupt PNG: ") + sink.message);
  }
  png_destroy_read_struct(&png, &info, nullptr);
  std::fclose(file);
  return image;
}

}  // namespace wb
