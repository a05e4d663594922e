#include "io/internal/mcap_compression.h"

#include <lz4frame.h>
#include <zstd.h>

#include <memory>
#include <stdexcept>

namespace wb::internal {
namespace {

// zstd level 3 (libzstd's own default): on a 3-loop circle recording it gives
// nearly the size of level 9 at a fraction of its time (docs/performance.md).
constexpr int kZstdLevel = 3;
// LZ4 level 0: the fast (non-HC) compressor; lz4 is the "fast" choice.
constexpr int kLz4Level = 0;

std::string CompressZstd(const std::string& records) {
  std::string out(ZSTD_compressBound(records.size()), '\0');
  // ZSTD_compress runs in the calling thread (no workers): deterministic output.
  const size_t size = ZSTD_compress(out.data(), out.size(), records.data(), records.size(), kZstdLevel);
  if (ZSTD_isError(size)) {
    throw std::runtime_error(std::string("McapWriter: zstd compression failed: ") + ZSTD_getErrorName(size));
  }
  out.resize(size);
  return out;
}

LZ4F_preferences_t Lz4Preferences(size_t content_size) {
  LZ4F_preferences_t preferences{};  // 64 KiB linked blocks, no checksums: the chunk CRC covers the records
  preferences.compressionLevel = kLz4Level;
  preferences.frameInfo.contentSize = content_size;  // lets a reader check the size up front
  return preferences;
}

std::string CompressLz4(const std::string& records) {
  const LZ4F_preferences_t preferences = Lz4Preferences(records.size());
  std::string out(LZ4F_compressFrameBound(records.size(), &preferences), '\0');
  const size_t size = LZ4F_compressFrame(out.data(), out.size(), records.data(), records.size(), &preferences);
  if (LZ4F_isError(size)) {
    throw std::runtime_error(std::string("McapWriter: lz4 compression failed: ") + LZ4F_getErrorName(size));
  }
  out.resize(size);
  return out;
}

bool DecompressZstd(const uint8_t* data, uint64_t size, std::vector<uint8_t>* out, std::string* why) {
  const size_t written = ZSTD_decompress(out->data(), out->size(), data, size);
  if (ZSTD_isError(written)) {
    *why = std::string("zstd: ") + ZSTD_getErrorName(written);
    return false;
  }
  if (written != out->size()) {
    *why = "zstd data decompresses to " + std::to_string(written) + " bytes";
    return false;
  }
  return true;
}

bool DecompressLz4(const uint8_t* data, uint64_t size, std::vector<uint8_t>* out, std::string* why) {
  LZ4F_dctx* raw = nullptr;
  if (LZ4F_isError(LZ4F_createDecompressionContext(&raw, LZ4F_VERSION))) {
    *why = "lz4: cannot create a decompression context";
    return false;
  }
  const std::unique_ptr<LZ4F_dctx, decltype(&LZ4F_freeDecompressionContext)> context(
      raw, &LZ4F_freeDecompressionContext);
  uint64_t in = 0, written = 0;
  size_t hint = 1;  // LZ4F_decompress's "bytes still expected"; 0 once the frame is complete
  while (hint != 0 && in < size) {
    size_t out_size = out->size() - written, in_size = size - in;
    hint = LZ4F_decompress(context.get(), out->data() + written, &out_size, data + in, &in_size, nullptr);
    if (LZ4F_isError(hint)) {
      *why = std::string("lz4: ") + LZ4F_getErrorName(hint);
      return false;
    }
    in += in_size;
    written += out_size;
    if (in_size == 0 && out_size == 0) break;  // output full, frame not done
  }
  if (hint != 0) {
    *why = "lz4 frame incomplete after " + std::to_string(in) + " bytes (" + std::to_string(written) +
           " decompressed)";
    return false;
  }
  if (in != size || written != out->size()) {
    *why = "lz4 frame ends after " + std::to_string(in) + " bytes and " + std::to_string(written) +
           " decompressed bytes";
    return false;
  }
  return true;
}

}  // namespace

bool IsKnownMcapCompression(const std::string& compression) {
  return compression.empty() || compression == "zstd" || compression == "lz4";
}

std::string CompressMcapChunk(const std::string& compression, const std::string& records) {
  if (compression == "zstd") return CompressZstd(records);
  if (compression == "lz4") return CompressLz4(records);
  throw std::runtime_error("McapWriter: unknown chunk compression '" + compression + "'");
}

bool DecompressMcapChunk(const std::string& compression, const uint8_t* data, uint64_t size,
                         uint64_t uncompressed_size, std::vector<uint8_t>* out, std::string* why) {
  if (compression != "zstd" && compression != "lz4") {
    *why = "chunk compression '" + compression + "' is not supported; expected \"\", \"zstd\" or \"lz4\"";
    return false;
  }
  out->assign(uncompressed_size, 0);
  return compression == "zstd" ? DecompressZstd(data, size, out, why) : DecompressLz4(data, size, out, why);
}

}  // namespace wb::internal
