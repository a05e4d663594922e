#include "io/internal/mcap_summary.h"

#include <map>
#include <set>
#include <utility>

#include "io/internal/mcap_format.h"
#include "io/internal/mcap_records.h"

namespace wb::internal {
namespace {

using Chunk = McapDataSection::Chunk;

McapStatistics ParseStatistics(FieldReader& r) {
  McapStatistics s;
  s.message_count = r.U64("statistics message_count");
  s.schema_count = r.U16("statistics schema_count");
  s.channel_count = r.U32("statistics channel_count");
  s.attachment_count = r.U32("statistics attachment_count");
  s.metadata_count = r.U32("statistics metadata_count");
  s.chunk_count = r.U32("statistics chunk_count");
  s.message_start_time_ns = r.U64("statistics message_start_time");
  s.message_end_time_ns = r.U64("statistics message_end_time");
  s.channel_message_counts = r.U16U64Map("statistics channel_message_counts");
  return s;
}

McapChunkIndex ParseChunkIndex(FieldReader& r) {
  McapChunkIndex c;
  c.message_start_time_ns = r.U64("chunk index message_start_time");
  c.message_end_time_ns = r.U64("chunk index message_end_time");
  c.chunk_start_offset = r.U64("chunk index chunk_start_offset");
  c.chunk_length = r.U64("chunk index chunk_length");
  c.message_index_offsets = r.U16U64Map("chunk index message_index_offsets");
  c.message_index_length = r.U64("chunk index message_index_length");
  c.compression = r.String("chunk index compression");
  c.compressed_size = r.U64("chunk index compressed_size");
  c.uncompressed_size = r.U64("chunk index uncompressed_size");
  return c;
}

// Whether a chunk index describes 'chunk' and its message indexes exactly.
bool Describes(const McapChunkIndex& c, const Chunk& chunk) {
  return c.chunk_length == chunk.length && c.message_start_time_ns == chunk.start_time_ns &&
         c.message_end_time_ns == chunk.end_time_ns && c.compression == chunk.compression &&
         c.compressed_size == chunk.compressed_size && c.uncompressed_size == chunk.uncompressed_size &&
         c.message_index_length == chunk.message_index_length &&
         (c.message_index_offsets.empty() ||
          c.message_index_offsets == chunk.message_index_offsets);
}

// The checks, one step per record kind; 'pos_' is the record being checked.
class SummaryReader {
 public:
  SummaryReader(const std::string& path, const McapFooter& footer, uint64_t max_record_bytes,
                const McapDataSection& data)
      : path_(path), footer_(footer), max_record_bytes_(max_record_bytes), data_(data) {}

  McapSummary Read() {
    if (footer_.summary_start == 0) {
      if (footer_.summary_offset_start != 0)
        Fail(footer_.offset, "summary offsets without a summary section");
      return {};
    }
    ReadBytes();
    const uint64_t summary_end =
        footer_.summary_offset_start != 0 ? footer_.summary_offset_start : footer_.offset;
    ForEachRecord(footer_.summary_start, summary_end,
                  [this](uint8_t op, FieldReader& r, uint64_t record_length) {
                    OnSummaryRecord(op, r, record_length);
                  });
    CheckEveryChunkAndChannelIndexed();
    if (footer_.summary_offset_start != 0) {
      ForEachRecord(footer_.summary_offset_start, footer_.offset,
                    [this](uint8_t op, FieldReader& r, uint64_t) { OnSummaryOffset(op, r); });
    }
    return std::move(result_);
  }

 private:
  [[noreturn]] void Fail(uint64_t offset, const std::string& what) const {
    FailAt(path_, offset, what);
  }

  // Summary + summary offsets + the footer fields the summary CRC covers.
  void ReadBytes() {
    McapFile file(path_);
    const uint64_t crc_end = footer_.offset + kMcapRecordPrefixSize + 16;
    if (crc_end - footer_.summary_start > max_record_bytes_) {
      Fail(footer_.summary_start, "summary section of " +
                                      std::to_string(crc_end - footer_.summary_start) +
                                      " bytes exceeds the limit of " +
                                      std::to_string(max_record_bytes_) +
                                      " bytes (corrupt summary_start?)");
    }
    bytes_ = file.Read(footer_.summary_start, crc_end - footer_.summary_start);
    if (footer_.summary_crc != 0) {
      const uint32_t actual = Crc32(0, bytes_.data(), bytes_.size());
      if (actual != footer_.summary_crc) {
        Fail(crc_end, "summary CRC " + Hex(actual) + " does not match the stored " +
                          Hex(footer_.summary_crc));
      }
    }
  }

  // Calls handle(op, reader, record length) for the records in [begin, end).
  template <typename Handle>
  void ForEachRecord(uint64_t begin, uint64_t end, const Handle& handle) {
    for (pos_ = begin; pos_ < end;) {
      FieldReader p(path_, bytes_.data() + (pos_ - footer_.summary_start), end - pos_, pos_);
      const uint8_t op = p.U8("opcode");
      const uint64_t length = p.U64("record length");
      if (length > p.remaining()) {
        Fail(pos_, "record (opcode " + Hex(op) + ") of length " + std::to_string(length) +
                       " runs past the end of its section at " + std::to_string(end));
      }
      FieldReader r(path_, p.current(), length, pos_ + kMcapRecordPrefixSize);
      handle(op, r, kMcapRecordPrefixSize + length);
      pos_ += kMcapRecordPrefixSize + length;
    }
  }

  void OnSummaryRecord(uint8_t op, FieldReader& r, uint64_t record_length) {
    if (op != current_group_) {
      if (groups_.count(op) != 0)
        Fail(pos_, "summary records are not grouped by opcode (" + Hex(op) + ")");
      groups_[op] = {pos_, 0};
      current_group_ = op;
    }
    groups_[op].second += record_length;
    switch (static_cast<McapOp>(op)) {
      case McapOp::kSchema:
        OnSchemaCopy(r);
        break;
      case McapOp::kChannel:
        OnChannelCopy(r);
        break;
      case McapOp::kStatistics:
        OnStatistics(r);
        break;
      case McapOp::kChunkIndex:
        OnChunkIndex(r);
        break;
      case McapOp::kMetadataIndex:
        OnMetadataIndex(r);
        break;
      case McapOp::kAttachmentIndex:
        break;  // attachments are not validated (the bench writes none)
      default:
        Fail(pos_, "opcode " + Hex(op) + " is not allowed in the summary section");
    }
  }

  void OnSchemaCopy(FieldReader& r) {
    const McapSchema s = ParseSchema(r);
    const auto it = data_.schemas.find(s.id);
    if (it == data_.schemas.end() || !(it->second == s)) {
      Fail(pos_, "summary schema " + std::to_string(s.id) +
                     " is not a copy of a data-section schema");
    }
  }

  void OnChannelCopy(FieldReader& r) {
    const McapChannel c = ParseChannel(r);
    const auto it = data_.channels.find(c.id);
    if (it == data_.channels.end() || !(it->second == c)) {
      Fail(pos_, "summary channel " + std::to_string(c.id) +
                     " is not a copy of a data-section channel");
    }
    summary_channels_.insert(c.id);
  }

  void OnStatistics(FieldReader& r) {
    if (result_.statistics) Fail(pos_, "second Statistics record");
    const McapStatistics s = ParseStatistics(r);
    const auto expect = [&](const char* what, uint64_t stored, uint64_t actual) {
      if (stored != actual) {
        Fail(pos_, std::string("statistics ") + what + " is " + std::to_string(stored) +
                       ", the data section has " + std::to_string(actual));
      }
    };
    expect("message_count", s.message_count, data_.message_count);
    expect("schema_count", s.schema_count, data_.schemas.size());
    expect("channel_count", s.channel_count, data_.channels.size());
    expect("attachment_count", s.attachment_count, data_.attachment_count);
    expect("metadata_count", s.metadata_count, data_.metadata.size());
    expect("chunk_count", s.chunk_count, data_.chunks.size());
    expect("message_start_time", s.message_start_time_ns, data_.message_start_time_ns);
    expect("message_end_time", s.message_end_time_ns, data_.message_end_time_ns);
    if (!s.channel_message_counts.empty() &&
        s.channel_message_counts != data_.channel_message_counts) {
      Fail(pos_, "statistics channel_message_counts differ from the messages in the data section");
    }
    result_.statistics = s;
  }

  void OnChunkIndex(FieldReader& r) {
    McapChunkIndex c = ParseChunkIndex(r);
    const Chunk* chunk = nullptr;
    for (const Chunk& candidate : data_.chunks) {
      if (candidate.offset == c.chunk_start_offset) chunk = &candidate;
    }
    if (chunk == nullptr) {
      Fail(pos_, "chunk index points to offset " + std::to_string(c.chunk_start_offset) +
                     ", where no Chunk record starts");
    }
    if (!Describes(c, *chunk)) {
      Fail(pos_, "chunk index for the chunk at " + std::to_string(c.chunk_start_offset) +
                     " disagrees with the chunk or its message indexes (length, times, sizes, "
                     "compression or message index offsets)");
    }
    indexed_chunks_.insert(c.chunk_start_offset);
    result_.chunk_indexes.push_back(std::move(c));
  }

  void OnMetadataIndex(FieldReader& r) {
    const uint64_t offset = r.U64("metadata index offset");
    const uint64_t length = r.U64("metadata index length");
    const std::string name = r.String("metadata index name");
    const auto it = data_.metadata_records.find(offset);
    if (it == data_.metadata_records.end() || it->second.first != length ||
        it->second.second != name) {
      Fail(pos_, "metadata index ('" + name + "' at " + std::to_string(offset) +
                     ") does not match a Metadata record");
    }
    ++metadata_index_count_;
  }

  // An indexed file indexes every chunk and copies every channel; metadata
  // indexes, if any, cover every Metadata record.
  void CheckEveryChunkAndChannelIndexed() const {
    const uint64_t at = footer_.summary_start;
    if (!result_.chunk_indexes.empty()) {
      if (indexed_chunks_.size() != data_.chunks.size()) {
        Fail(at, std::to_string(data_.chunks.size()) + " chunks but " +
                     std::to_string(indexed_chunks_.size()) + " chunk indexes");
      }
      for (const auto& [id, channel] : data_.channels) {
        if (summary_channels_.count(id) == 0) {
          Fail(at, "indexed file without a summary copy of channel " + std::to_string(id));
        }
      }
    }
    if (metadata_index_count_ != 0 && metadata_index_count_ != data_.metadata.size()) {
      Fail(at, std::to_string(data_.metadata.size()) + " metadata records but " +
                   std::to_string(metadata_index_count_) + " metadata indexes");
    }
  }

  void OnSummaryOffset(uint8_t op, FieldReader& r) {
    if (op != static_cast<uint8_t>(McapOp::kSummaryOffset)) {
      Fail(pos_, "expected a Summary Offset record (opcode 0x0e), found " + Hex(op));
    }
    McapSummaryOffset s;
    s.group_opcode = r.U8("summary offset group_opcode");
    s.group_start = r.U64("summary offset group_start");
    s.group_length = r.U64("summary offset group_length");
    const auto it = groups_.find(s.group_opcode);
    if (it == groups_.end() || it->second != std::make_pair(s.group_start, s.group_length) ||
        !offset_groups_.insert(s.group_opcode).second) {
      Fail(pos_, "summary offset for opcode " + Hex(s.group_opcode) +
                     " does not match the group's position in the summary section");
    }
    result_.summary_offsets.push_back(s);
  }

  const std::string& path_;
  const McapFooter& footer_;
  const uint64_t max_record_bytes_;
  const McapDataSection& data_;

  std::vector<uint8_t> bytes_;  // from summary_start to the end of the CRC-covered footer
  uint64_t pos_ = 0;
  std::map<uint8_t, std::pair<uint64_t, uint64_t>> groups_;  // opcode -> (start, length)
  uint8_t current_group_ = 0;
  std::set<uint64_t> indexed_chunks_;
  std::set<uint16_t> summary_channels_;
  uint64_t metadata_index_count_ = 0;
  std::set<uint8_t> offset_groups_;
  McapSummary result_;
};

}  // namespace

McapSummary ReadMcapSummary(const std::string& path, const McapFooter& footer,
                            uint64_t max_record_bytes, const McapDataSection& data) {
  return SummaryReader(path, footer, max_record_bytes, data).Read();
}

}  // namespace wb::internal
