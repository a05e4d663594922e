#pragma once

// MCAP constants shared by McapWriter and McapReader
// [mcap-spec: Records].

#include <array>
#include <cstdint>

namespace wb::internal {

// 0x89 'M' 'C' 'A' 'P' '0' '\r' '\n': leading and trailing magic, major version 0.
inline constexpr std::array<uint8_t, 8> kMcapMagic = {0x89, 'M', 'C', 'A', 'P', 0x30, '\r', '\n'};

// Opcode (1 byte) + content length (uint64) before every record's content.
inline constexpr uint64_t kMcapRecordPrefixSize = 9;
// Footer content: summary_start u64, summary_offset_start u64, summary_crc u32.
inline constexpr uint64_t kMcapFooterContentSize = 20;

enum class McapOp : uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kAttachment = 0x09,
  kAttachmentIndex = 0x0A,
  kStatistics = 0x0B,
  kMetadata = 0x0C,
  kMetadataIndex = 0x0D,
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F,
};

}  // namespace wb::internal
