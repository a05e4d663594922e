#pragma once

// The small MCAP file the McapWriter/McapReader tests write and damage:
// two schemas, three channels (one never used), 40 messages with unique
// payload markers, one metadata record in the middle; 256-byte chunks so
// the file has several chunks.

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "io/mcap_writer.h"

namespace wb::testing {

inline void WriteFileBytes(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

inline std::vector<uint8_t> Payload(const std::string& text) { return {text.begin(), text.end()}; }

// 'compression' as McapWriterOptions: "" (markers readable in the file bytes), "zstd" or "lz4".
inline std::string WriteSmallFile(const std::string& compression) {
  std::ostringstream out;
  McapWriterOptions options;
  options.library = "mcap_writer_test";
  options.chunk_size_bytes = 256;
  options.compression = compression;
  McapWriter writer(out, options);
  const uint16_t schema_a = writer.AddSchema("pkg/msg/A", "ros2msg", "int32 a\n");
  const uint16_t schema_b = writer.AddSchema("pkg/msg/B", "ros2msg", "string b\n");
  const uint16_t ch_a = writer.AddChannel(schema_a, "/a", "cdr", {{"offered_qos_profiles", ""}});
  const uint16_t ch_b = writer.AddChannel(schema_b, "/b", "cdr");
  writer.AddChannel(schema_b, "/unused", "cdr");
  for (uint32_t i = 0; i < 20; ++i) {
    writer.Write(ch_a, i, 1000 + 10 * i, 1000 + 10 * i, Payload("A-MARKER-" + std::to_string(i)));
    writer.Write(ch_b, i, 1005 + 10 * i, 1001 + 10 * i, Payload("B-MARKER-" + std::to_string(i)));
    if (i == 9) writer.AddMetadata("provenance", {{"seed", "42"}, {"track", "oval"}});
  }
  writer.Finish();
  return out.str();
}

}  // namespace wb::testing
