#pragma once

// The summary section of an MCAP file for McapReader, checked against what
// the data section really holds: its CRC, Schema and Channel copies,
// Statistics, ChunkIndex and MetadataIndex records, grouping by opcode, and
// the SummaryOffset records [mcap-spec: File Structure, Records, Summary Section].

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "io/internal/mcap_data_section.h"
#include "io/mcap_reader.h"

namespace wb::internal {

// The Footer's fields (offsets are absolute; 0 means absent).
struct McapFooter {
  uint64_t offset = 0;  // of the Footer record itself
  uint64_t summary_start = 0;
  uint64_t summary_offset_start = 0;
  uint32_t summary_crc = 0;
};

struct McapSummary {
  std::optional<McapStatistics> statistics;
  std::vector<McapChunkIndex> chunk_indexes;
  std::vector<McapSummaryOffset> summary_offsets;
};

// Reads and validates the summary section of 'path' (empty without one).
// Throws std::runtime_error (FailAt) on the first violation.
McapSummary ReadMcapSummary(const std::string& path, const McapFooter& footer,
                            uint64_t max_record_bytes, const McapDataSection& data);

}  // namespace wb::internal
