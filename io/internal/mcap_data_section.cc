#include "io/internal/mcap_data_section.h"

#include <algorithm>
#include <optional>

#include "io/internal/mcap_compression.h"
#include "io/internal/mcap_format.h"
#include "io/internal/mcap_records.h"

namespace wb::internal {
namespace {

using MessageCallback = std::function<void(const McapMessage&)>;
using Chunk = McapDataSection::Chunk;

// One top-level record as read from the file.
struct Record {
  uint64_t offset = 0;  // of its opcode
  uint8_t op = 0;
  uint64_t length = 0;  // of its content
  std::vector<uint8_t> prefix, content;
};

// The chunk whose MessageIndex records may follow: its messages by offset
// within the chunk records, and which channels have been indexed so far.
struct OpenChunk {
  size_t chunk = 0;
  std::map<uint64_t, std::pair<uint16_t, uint64_t>> messages;  // offset -> (channel, log_time)
  std::map<uint16_t, uint64_t> channel_counts;
};

// The pass itself: one step per record kind, each checking that record
// against what came before it.
class DataSectionScanner {
 public:
  DataSectionScanner(const std::string& path, uint64_t data_limit, uint64_t max_record_bytes,
                     const MessageCallback& on_message)
      : path_(path),
        file_(path),
        data_limit_(data_limit),
        max_record_bytes_(max_record_bytes),
        on_message_(on_message) {}

  McapDataSection Scan() {
    uint64_t pos = kMcapMagic.size();
    while (pos < data_limit_ && !seen_data_end_) {
      const Record record = ReadRecord(pos);
      FieldReader r(path_, record.content.data(), record.content.size(),
                    pos + kMcapRecordPrefixSize);
      if (record.op != static_cast<uint8_t>(McapOp::kMessageIndex)) CloseChunk(pos);
      if (pos == kMcapMagic.size()) {
        OnHeader(record, r);
      } else {
        OnRecord(record, r);
      }
      crc_ = Crc32(crc_, record.prefix.data(), record.prefix.size());
      crc_ = Crc32(crc_, record.content.data(), record.content.size());
      pos += kMcapRecordPrefixSize + record.length;
    }
    if (!seen_data_end_) Fail(pos, "no DataEnd record before the summary or footer");
    if (pos != data_limit_) {
      Fail(pos, "data section ends here, but the footer puts the next section at " +
                    std::to_string(data_limit_));
    }
    return std::move(result_);
  }

 private:
  [[noreturn]] void Fail(uint64_t offset, const std::string& what) const {
    FailAt(path_, offset, what);
  }

  // The record at 'pos', its length checked before its content is read.
  Record ReadRecord(uint64_t pos) {
    if (data_limit_ - pos < kMcapRecordPrefixSize) {
      Fail(pos,
           "record header runs past the end of the data section at " + std::to_string(data_limit_));
    }
    Record record;
    record.offset = pos;
    record.prefix = file_.Read(pos, kMcapRecordPrefixSize);
    FieldReader p(path_, record.prefix.data(), record.prefix.size(), pos);
    record.op = p.U8("opcode");
    record.length = p.U64("record length");
    if (record.length > max_record_bytes_) {
      Fail(pos, "record length " + std::to_string(record.length) + " exceeds the limit of " +
                    std::to_string(max_record_bytes_) + " bytes (corrupt length field?)");
    }
    if (record.length > data_limit_ - pos - kMcapRecordPrefixSize) {
      Fail(pos, "record (opcode " + Hex(record.op) + ") of length " + std::to_string(record.length) +
                    " runs past the end of the data section at " + std::to_string(data_limit_) +
                    " (file truncated or corrupt?)");
    }
    record.content = file_.Read(pos + kMcapRecordPrefixSize, record.length);
    return record;
  }

  void OnHeader(const Record& record, FieldReader& r) {
    if (record.op != static_cast<uint8_t>(McapOp::kHeader)) {
      Fail(record.offset,
           "expected the Header record (opcode 0x01) first, found opcode " + Hex(record.op));
    }
    result_.header.profile = r.String("header profile");
    result_.header.library = r.String("header library");
  }

  void OnRecord(const Record& record, FieldReader& r) {
    const uint64_t at = record.offset;
    switch (static_cast<McapOp>(record.op)) {
      case McapOp::kSchema:
        OnSchema(r, at);
        break;
      case McapOp::kChannel:
        OnChannel(r, at);
        break;
      case McapOp::kMessage:
        OnMessage(r, at);
        break;
      case McapOp::kChunk:
        OnChunk(record, r);
        break;
      case McapOp::kMessageIndex:
        OnMessageIndex(record, r);
        break;
      case McapOp::kMetadata:
        OnMetadata(record, r);
        break;
      case McapOp::kAttachment:
        ++result_.attachment_count;  // counted only: the bench writes none
        break;
      case McapOp::kDataEnd:
        OnDataEnd(r, at);
        break;
      case McapOp::kHeader:
      case McapOp::kFooter:
      case McapOp::kChunkIndex:
      case McapOp::kAttachmentIndex:
      case McapOp::kStatistics:
      case McapOp::kMetadataIndex:
      case McapOp::kSummaryOffset:
        Fail(at, "opcode " + Hex(record.op) + " is not allowed in the data section");
      default:
        if (record.op == 0) Fail(at, "opcode 0x00 is invalid (corrupt data?)");
        break;  // unknown or private (>= 0x80) records are skipped, as the spec asks
    }
  }

  void OnSchema(FieldReader& r, uint64_t at) {
    McapSchema s = ParseSchema(r);
    if (s.id == 0) Fail(at, "schema id 0 is invalid");
    const auto [it, inserted] = result_.schemas.emplace(s.id, s);
    if (!inserted && !(it->second == s))
      Fail(at, "schema " + std::to_string(s.id) + " redefined differently");
  }

  void OnChannel(FieldReader& r, uint64_t at) {
    McapChannel c = ParseChannel(r);
    if (c.schema_id != 0 && result_.schemas.count(c.schema_id) == 0) {
      Fail(at, "channel " + std::to_string(c.id) + " refers to schema " +
                   std::to_string(c.schema_id) + ", which has not appeared before it");
    }
    const auto [it, inserted] = result_.channels.emplace(c.id, c);
    if (!inserted && !(it->second == c))
      Fail(at, "channel " + std::to_string(c.id) + " redefined differently");
  }

  McapMessage OnMessage(FieldReader& r, uint64_t at) {
    McapMessage m;
    m.channel_id = r.U16("message channel_id");
    m.sequence = r.U32("message sequence");
    m.log_time_ns = r.U64("message log_time");
    m.publish_time_ns = r.U64("message publish_time");
    if (result_.channels.count(m.channel_id) == 0) {
      Fail(at, "message on channel " + std::to_string(m.channel_id) +
                   ", which has not appeared before it");
    }
    result_.message_start_time_ns = result_.message_count == 0
                                        ? m.log_time_ns
                                        : std::min(result_.message_start_time_ns, m.log_time_ns);
    result_.message_end_time_ns = result_.message_count == 0
                                      ? m.log_time_ns
                                      : std::max(result_.message_end_time_ns, m.log_time_ns);
    ++result_.message_count;
    ++result_.channel_message_counts[m.channel_id];
    if (on_message_) {
      m.data.assign(r.current(), r.current() + r.remaining());
      on_message_(m);
    }
    return m;
  }

  void OnChunk(const Record& record, FieldReader& r) {
    Chunk chunk;
    chunk.offset = record.offset;
    chunk.length = kMcapRecordPrefixSize + record.length;
    chunk.start_time_ns = r.U64("chunk message_start_time");
    chunk.end_time_ns = r.U64("chunk message_end_time");
    chunk.uncompressed_size = r.U64("chunk uncompressed_size");
    const uint32_t uncompressed_crc = r.U32("chunk uncompressed_crc");
    chunk.compression = r.String("chunk compression");
    chunk.compressed_size = r.U64("chunk records length");
    const uint64_t records_offset = r.file_offset();
    if (chunk.compressed_size > r.remaining() ||
        (chunk.compression.empty() && chunk.uncompressed_size != chunk.compressed_size)) {
      Fail(records_offset, "chunk records length " + std::to_string(chunk.compressed_size) +
                               ", uncompressed_size " + std::to_string(chunk.uncompressed_size) +
                               " and the " + std::to_string(r.remaining()) +
                               " bytes left in the record must agree");
    }
    std::vector<uint8_t> decompressed;
    const uint8_t* records =
        chunk.compression.empty() ? r.current() : Decompress(chunk, r.current(), records_offset, decompressed);
    if (uncompressed_crc != 0) {
      const uint32_t actual = Crc32(0, records, chunk.uncompressed_size);
      if (actual != uncompressed_crc) {
        Fail(records_offset, "chunk CRC " + Hex(actual) + (chunk.compression.empty() ? "" : " of the decompressed records") +
                                 " does not match the stored " + Hex(uncompressed_crc));
      }
    }
    OpenChunk open{result_.chunks.size(), {}, {}};
    if (chunk.compression.empty()) {
      OnChunkRecords(chunk, records, records_offset, open);
    } else {
      // Offsets inside count from the decompressed records: placed at the chunk instead.
      try {
        OnChunkRecords(chunk, records, 0, open);
      } catch (const McapFormatError& e) {
        Fail(chunk.offset, "in the " + chunk.compression + " chunk's decompressed records at byte " +
                               std::to_string(e.offset()) + ": " + e.what_only());
      }
    }
    result_.chunks.push_back(chunk);
    open_chunk_ = std::move(open);
  }

  // The chunk's records decompressed into 'out'; its size is checked before allocating.
  const uint8_t* Decompress(const Chunk& chunk, const uint8_t* data, uint64_t records_offset,
                            std::vector<uint8_t>& out) const {
    if (!IsKnownMcapCompression(chunk.compression)) {
      Fail(chunk.offset, "chunk compression '" + chunk.compression +
                             "' is not supported; expected \"\" (none), \"zstd\" or \"lz4\"");
    }
    if (chunk.uncompressed_size > max_record_bytes_) {
      Fail(chunk.offset, "chunk uncompressed_size " + std::to_string(chunk.uncompressed_size) +
                             " exceeds the limit of " + std::to_string(max_record_bytes_) +
                             " bytes (corrupt size field?)");
    }
    std::string why;
    if (!DecompressMcapChunk(chunk.compression, data, chunk.compressed_size, chunk.uncompressed_size, &out,
                             &why)) {
      Fail(records_offset, "the " + std::to_string(chunk.compressed_size) + " bytes of " + chunk.compression +
                               " chunk records do not decompress to the uncompressed_size of " +
                               std::to_string(chunk.uncompressed_size) + " bytes: " + why);
    }
    return out.data();
  }

  // The Schema, Channel and Message records inside a chunk.
  void OnChunkRecords(const Chunk& chunk, const uint8_t* records, uint64_t records_offset,
                      OpenChunk& open) {
    uint64_t inner = 0;
    while (inner < chunk.uncompressed_size) {
      const uint64_t at = records_offset + inner;
      FieldReader ip(path_, records + inner, chunk.uncompressed_size - inner, at);
      const uint8_t inner_op = ip.U8("chunk record opcode");
      const uint64_t inner_length = ip.U64("chunk record length");
      if (inner_length > ip.remaining()) {
        Fail(at, "record in chunk of length " + std::to_string(inner_length) +
                     " runs past the end of the chunk records");
      }
      FieldReader ir(path_, ip.current(), inner_length, at + kMcapRecordPrefixSize);
      switch (static_cast<McapOp>(inner_op)) {
        case McapOp::kSchema:
          OnSchema(ir, at);
          break;
        case McapOp::kChannel:
          OnChannel(ir, at);
          break;
        case McapOp::kMessage:
          OnChunkMessage(ir, at, inner, chunk, open);
          break;
        default:
          Fail(at, "opcode " + Hex(inner_op) +
                       " inside a chunk; expected Schema, Channel or Message");
      }
      inner += kMcapRecordPrefixSize + inner_length;
    }
  }

  void OnChunkMessage(FieldReader& r, uint64_t at, uint64_t offset_in_chunk, const Chunk& chunk,
                      OpenChunk& open) {
    const McapMessage m = OnMessage(r, at);
    if (m.log_time_ns < chunk.start_time_ns || m.log_time_ns > chunk.end_time_ns) {
      Fail(at, "message log_time " + std::to_string(m.log_time_ns) + " outside the chunk's [" +
                   std::to_string(chunk.start_time_ns) + ", " + std::to_string(chunk.end_time_ns) +
                   "]");
    }
    open.messages[offset_in_chunk] = {m.channel_id, m.log_time_ns};
    ++open.channel_counts[m.channel_id];
  }

  void OnMessageIndex(const Record& record, FieldReader& r) {
    const uint64_t at = record.offset;
    if (!open_chunk_) Fail(at, "MessageIndex record not directly after a Chunk");
    Chunk& chunk = result_.chunks[open_chunk_->chunk];
    const uint16_t channel_id = r.U16("message index channel_id");
    if (!chunk.message_index_offsets.emplace(channel_id, at).second) {
      Fail(at, "second MessageIndex for channel " + std::to_string(channel_id));
    }
    const uint64_t count = CountIndexedMessages(r.Sub("message index records"), channel_id);
    if (count != open_chunk_->channel_counts[channel_id]) {
      Fail(at, "message index of channel " + std::to_string(channel_id) + " lists " +
                   std::to_string(count) + " messages, the chunk holds " +
                   std::to_string(open_chunk_->channel_counts[channel_id]));
    }
    chunk.message_index_length += kMcapRecordPrefixSize + record.length;
    ++result_.message_index_count;
  }

  // The entries of one MessageIndex, each checked to point at a message of
  // its channel in the open chunk.
  uint64_t CountIndexedMessages(FieldReader entries, uint16_t channel_id) const {
    uint64_t count = 0;
    while (entries.remaining() > 0) {
      const uint64_t at = entries.file_offset();
      const uint64_t log_time_ns = entries.U64("message index log_time");
      const uint64_t offset = entries.U64("message index offset");
      const auto it = open_chunk_->messages.find(offset);
      if (it == open_chunk_->messages.end() || it->second.first != channel_id ||
          it->second.second != log_time_ns) {
        Fail(at, "message index entry (log_time " + std::to_string(log_time_ns) + ", offset " +
                     std::to_string(offset) + ") does not point to a message of channel " +
                     std::to_string(channel_id) + " in the preceding chunk");
      }
      ++count;
    }
    return count;
  }

  // A chunk followed by some MessageIndex records must have one per channel.
  void CloseChunk(uint64_t at) {
    if (!open_chunk_) return;
    const Chunk& chunk = result_.chunks[open_chunk_->chunk];
    if (!chunk.message_index_offsets.empty()) {
      for (const auto& [channel_id, count] : open_chunk_->channel_counts) {
        if (chunk.message_index_offsets.count(channel_id) == 0) {
          Fail(at, "chunk at " + std::to_string(chunk.offset) + " has messages on channel " +
                       std::to_string(channel_id) + " but no MessageIndex record for it");
        }
      }
    }
    open_chunk_.reset();
  }

  void OnMetadata(const Record& record, FieldReader& r) {
    McapMetadata m;
    m.name = r.String("metadata name");
    m.entries = r.StringMap("metadata entries");
    result_.metadata_records[record.offset] = {kMcapRecordPrefixSize + record.length, m.name};
    result_.metadata.push_back(std::move(m));
  }

  void OnDataEnd(FieldReader& r, uint64_t at) {
    const uint32_t stored = r.U32("data_section_crc");
    if (stored != 0 && stored != crc_) {
      Fail(at, "data section CRC " + Hex(crc_) + " does not match the stored " + Hex(stored));
    }
    seen_data_end_ = true;
  }

  const std::string& path_;
  McapFile file_;
  const uint64_t data_limit_;
  const uint64_t max_record_bytes_;
  const MessageCallback& on_message_;

  McapDataSection result_;
  std::optional<OpenChunk> open_chunk_;
  uint32_t crc_ = Crc32(0, kMcapMagic.data(), kMcapMagic.size());  // of every byte so far
  bool seen_data_end_ = false;
};

}  // namespace

McapDataSection ScanMcapDataSection(const std::string& path, uint64_t data_limit,
                                    uint64_t max_record_bytes,
                                    const std::function<void(const McapMessage&)>& on_message) {
  return DataSectionScanner(path, data_limit, max_record_bytes, on_message).Scan();
}

}  // namespace wb::internal
