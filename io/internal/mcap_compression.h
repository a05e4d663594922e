#pragma once

// Chunk compression for McapWriter and McapReader: the MCAP names "zstd"
// (Zstandard frame) and "lz4" (LZ4 frame format), "" for none
// [mcap-spec: Records, Chunk].

#include <cstdint>
#include <string>
#include <vector>

namespace wb::internal {

// Whether 'compression' is "", "zstd" or "lz4".
bool IsKnownMcapCompression(const std::string& compression);

// 'records' compressed with 'compression' ("zstd" or "lz4"). Levels are fixed
// and single-threaded, so that the same records give the same bytes (with
// the same libzstd/liblz4 versions). Throws std::runtime_error if the
// library fails.
std::string CompressMcapChunk(const std::string& compression, const std::string& records);

// Decompresses 'size' bytes into exactly 'uncompressed_size' bytes.
// Returns false with 'why' (what went wrong, for the caller to place) for an
// unknown compression, a damaged frame or a size that disagrees.
bool DecompressMcapChunk(const std::string& compression, const uint8_t* data, uint64_t size,
                         uint64_t uncompressed_size, std::vector<uint8_t>* out, std::string* why);

}  // namespace wb::internal
