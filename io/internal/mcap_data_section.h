#pragma once

// One validating pass over an MCAP data section for McapReader: the Header
// first, Schema/Channel before their messages, chunks with their CRC, their
// records and the MessageIndex records after them, Metadata, and DataEnd with
// the CRC of everything before it [mcap-spec: File Structure, Records, Summary Section].

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "io/mcap_reader.h"

namespace wb::internal {

// What one pass over the data section found; the summary is checked against it.
struct McapDataSection {
  struct Chunk {
    uint64_t offset = 0, length = 0;
    uint64_t start_time_ns = 0, end_time_ns = 0;
    std::string compression;  // "", "zstd" or "lz4"
    uint64_t compressed_size = 0, uncompressed_size = 0;  // of its records
    std::map<uint16_t, uint64_t> message_index_offsets;
    uint64_t message_index_length = 0;
  };
  McapHeader header;
  std::map<uint16_t, McapSchema> schemas;
  std::map<uint16_t, McapChannel> channels;
  std::vector<McapMetadata> metadata;
  std::map<uint64_t, std::pair<uint64_t, std::string>>
      metadata_records;  // offset -> (length, name)
  std::vector<Chunk> chunks;
  std::map<uint16_t, uint64_t> channel_message_counts;
  uint64_t message_count = 0, message_index_count = 0;
  uint64_t message_start_time_ns = 0, message_end_time_ns = 0;
  uint32_t attachment_count = 0;
};

// Validates the records of 'path' from the leading magic up to 'data_limit'
// (where the footer puts the summary, its offsets or itself), calling
// 'on_message' (may be empty) for every message in file order. Throws
// std::runtime_error (FailAt) on the first violation.
McapDataSection ScanMcapDataSection(const std::string& path, uint64_t data_limit,
                                    uint64_t max_record_bytes,
                                    const std::function<void(const McapMessage&)>& on_message);

}  // namespace wb::internal
