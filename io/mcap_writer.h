#pragma once

// Indexed, chunked MCAP writer, chunks zstd-, lz4- or not compressed (chunks with message
// and chunk indexes, [mcap-spec: Records, Summary Section]; the layout that Foxglove, rosbag2
// and @mcap/core read indexed):
//
//   Magic, Header{profile, library},
//   { Chunk{compressed: Schema/Channel records before their first message, Message...},
//     MessageIndex per channel in the chunk } every ~chunk_size_bytes,
//   Metadata records (between chunks), DataEnd{CRC of all bytes before it},
//   summary: Schema..., Channel..., Statistics, ChunkIndex..., MetadataIndex...,
//   SummaryOffset per group, Footer{summary CRC}, Magic.
//
// Output is a pure function of the calls made: no clocks, ordered containers.

#include <cstdint>
#include <map>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

namespace wb {

struct McapWriterOptions {
  // Header profile; "ros2" means cdr messages and ros2msg schemas [mcap-spec: registry.md, ros2 profile].
  std::string profile = "ros2";
  // Header library: the writing program and version, e.g. "whiskerbench 0.1.0".
  // Required, so that a file always says what produced it.
  std::string library;
  // A chunk is closed once its records reach this many bytes (about 1 MiB, also the default of
  // [mcap-cpp: McapWriterOptions]). Must be > 0.
  uint64_t chunk_size_bytes = 1 << 20;
  // Chunk compression, in MCAP's names: "zstd", "lz4" or "" (none). zstd by default, as
  // [mcap-cpp: McapWriterOptions]: it shrinks a recording to about a quarter (docs/performance.md)
  // and every MCAP reader decodes it. Levels are fixed, so same calls still give same bytes.
  std::string compression = "zstd";

  bool IsValid(std::string* why) const;
};

class McapWriter {
 public:
  // Writes the magic and the Header record to 'out' right away. 'out' must
  // outlive the writer; it is never seeked (offsets are counted), so any
  // binary ostream works. Throws std::runtime_error("McapWriter: <why>") for
  // invalid options.
  McapWriter(std::ostream& out, McapWriterOptions options);
  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;

  // Registers a schema; returns its id (1, 2, ...). Written into the data
  // section before the first message that uses it, and into the summary.
  uint16_t AddSchema(std::string_view name, std::string_view encoding, std::string_view data);
  // Registers a channel; 'schema_id' is 0 (no schema) or an AddSchema() id.
  // Returns the channel id (1, 2, ...).
  uint16_t AddChannel(uint16_t schema_id, std::string_view topic, std::string_view message_encoding,
                      const std::map<std::string, std::string>& metadata = {});

  // Appends one Message record to the current chunk.
  void Write(uint16_t channel_id, uint32_t sequence, uint64_t log_time_ns, uint64_t publish_time_ns,
             const uint8_t* data, size_t size);
  void Write(uint16_t channel_id, uint32_t sequence, uint64_t log_time_ns, uint64_t publish_time_ns,
             const std::vector<uint8_t>& data) {
    Write(channel_id, sequence, log_time_ns, publish_time_ns, data.data(), data.size());
  }

  // Writes a Metadata record to the data section (closing the open chunk:
  // chunks may hold only Schema, Channel and Message records).
  void AddMetadata(std::string_view name, const std::map<std::string, std::string>& entries);

  // Closes the last chunk and writes DataEnd, the summary, the footer and
  // the trailing magic, then flushes 'out'. Nothing may be written after.
  // Throws if the stream reports an error.
  void Finish();

 private:
  struct Schema {
    std::string name, encoding, data;
    bool written = false;  // already in the data section
  };
  struct Channel {
    uint16_t schema_id = 0;
    std::string topic, message_encoding;
    std::map<std::string, std::string> metadata;
    bool written = false;
  };

  std::string SchemaRecord(uint16_t id) const;
  std::string ChannelRecord(uint16_t id) const;
  std::string StatisticsRecord() const;
  void FlushChunk();
  // Writes bytes to 'out_', advancing offset_ and crc_.
  void Emit(const std::string& bytes);
  void CheckNotFinished(const char* caller) const;

  std::ostream& out_;
  const McapWriterOptions options_;
  uint64_t offset_ = 0;  // bytes written so far = file offset of the next byte
  uint32_t crc_ = 0;     // CRC-32 of the data section, later of the summary
  bool finished_ = false;

  std::vector<Schema> schemas_;    // id = index + 1
  std::vector<Channel> channels_;  // id = index + 1

  // The open chunk.
  std::string chunk_records_;
  uint64_t chunk_start_time_ns_ = 0, chunk_end_time_ns_ = 0;
  std::map<uint16_t, std::vector<std::pair<uint64_t, uint64_t>>>
      chunk_message_index_;  // channel -> (log_time, offset)

  // Summary material.
  std::vector<std::string> chunk_index_records_;
  std::vector<std::string> metadata_index_records_;
  uint64_t message_count_ = 0;
  uint64_t message_start_time_ns_ = 0, message_end_time_ns_ = 0;
  std::map<uint16_t, uint64_t> channel_message_counts_;
};

}  // namespace wb
