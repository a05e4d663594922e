#pragma once

// Validating reader for the MCAP files McapWriter produces (and other MCAP
// files with uncompressed, zstd or lz4 chunks): checks magic, record framing,
// Header/DataEnd/Footer placement, chunk and data/summary CRCs, message
// indexes, chunk indexes, statistics and summary offsets against what the
// data section really holds [mcap-spec: File Structure, Records, Summary Section].
//
// Every validation error is a std::runtime_error of the form
//   "McapReader: '<file>' at byte offset <N>: <what was expected>".
// Lengths read from the file are checked against the file size and
// McapReaderOptions::max_record_bytes before anything is allocated.

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace wb {

struct McapReaderOptions {
  // Largest record (content length), and largest summary section, accepted;
  // guards allocations against corrupt length or offset fields. 256 MiB is
  // far above McapWriter's 1 MiB chunks.
  uint64_t max_record_bytes = uint64_t{256} << 20;

  bool IsValid(std::string* why) const;
};

struct McapHeader {
  std::string profile;
  std::string library;
};

struct McapSchema {
  uint16_t id = 0;
  std::string name;
  std::string encoding;
  std::string data;
  bool operator==(const McapSchema& o) const {
    return id == o.id && name == o.name && encoding == o.encoding && data == o.data;
  }
};

struct McapChannel {
  uint16_t id = 0;
  uint16_t schema_id = 0;
  std::string topic;
  std::string message_encoding;
  std::map<std::string, std::string> metadata;
  bool operator==(const McapChannel& o) const {
    return id == o.id && schema_id == o.schema_id && topic == o.topic &&
           message_encoding == o.message_encoding && metadata == o.metadata;
  }
};

struct McapMessage {
  uint16_t channel_id = 0;
  uint32_t sequence = 0;
  uint64_t log_time_ns = 0;
  uint64_t publish_time_ns = 0;
  std::vector<uint8_t> data;
};

struct McapMetadata {
  std::string name;
  std::map<std::string, std::string> entries;
};

struct McapStatistics {
  uint64_t message_count = 0;
  uint16_t schema_count = 0;
  uint32_t channel_count = 0;
  uint32_t attachment_count = 0;
  uint32_t metadata_count = 0;
  uint32_t chunk_count = 0;
  uint64_t message_start_time_ns = 0;
  uint64_t message_end_time_ns = 0;
  std::map<uint16_t, uint64_t> channel_message_counts;
};

struct McapChunkIndex {
  uint64_t message_start_time_ns = 0;
  uint64_t message_end_time_ns = 0;
  uint64_t chunk_start_offset = 0;
  uint64_t chunk_length = 0;                           // including opcode and length prefix
  std::map<uint16_t, uint64_t> message_index_offsets;  // channel -> file offset
  uint64_t message_index_length = 0;
  std::string compression;
  uint64_t compressed_size = 0;
  uint64_t uncompressed_size = 0;
};

struct McapSummaryOffset {
  uint8_t group_opcode = 0;
  uint64_t group_start = 0;
  uint64_t group_length = 0;
};

class McapReader {
 public:
  // Opens and fully validates 'path' (one pass over the whole file; message
  // payloads are not kept). Throws std::runtime_error on any violation, and
  // std::invalid_argument("McapReader: <why>") for invalid options.
  explicit McapReader(std::string path, McapReaderOptions options = {});

  const std::string& path() const { return path_; }
  const McapHeader& header() const { return header_; }
  // From the data section; identical copies in the summary are checked.
  const std::map<uint16_t, McapSchema>& schemas() const { return schemas_; }
  const std::map<uint16_t, McapChannel>& channels() const { return channels_; }
  const std::vector<McapMetadata>& metadata() const { return metadata_; }
  // From the summary section (empty/absent for a file without summary).
  const std::optional<McapStatistics>& statistics() const { return statistics_; }
  const std::vector<McapChunkIndex>& chunk_indexes() const { return chunk_indexes_; }
  const std::vector<McapSummaryOffset>& summary_offsets() const { return summary_offsets_; }
  // Counted while validating.
  uint64_t message_count() const { return message_count_; }
  uint64_t chunk_count() const { return chunk_count_; }
  uint64_t message_index_count() const { return message_index_count_; }

  // The channel of 'topic'; throws if there is none (or more than one).
  const McapChannel& ChannelByTopic(const std::string& topic) const;

  // Calls 'on_message' for every message in file order, re-reading (and
  // re-validating) the data section, so memory stays at one chunk.
  void ForEachMessage(const std::function<void(const McapMessage&)>& on_message) const;
  // All messages of one topic, in file order.
  std::vector<McapMessage> ReadMessages(const std::string& topic) const;

 private:
  std::string path_;
  McapReaderOptions options_;
  // Where the data section ends: the summary, its offsets or the footer.
  uint64_t data_limit_ = 0;

  McapHeader header_;
  std::map<uint16_t, McapSchema> schemas_;
  std::map<uint16_t, McapChannel> channels_;
  std::vector<McapMetadata> metadata_;
  std::optional<McapStatistics> statistics_;
  std::vector<McapChunkIndex> chunk_indexes_;
  std::vector<McapSummaryOffset> summary_offsets_;
  uint64_t message_count_ = 0;
  uint64_t chunk_count_ = 0;
  uint64_t message_index_count_ = 0;
};

}  // namespace wb
