#include "io/mcap_reader.h"

#include <zlib.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "io/internal/mcap_format.h"

namespace wb {
namespace {

using internal::kMcapFooterContentSize;
using internal::kMcapMagic;
using internal::kMcapRecordPrefixSize;
using internal::McapOp;

[[noreturn]] void FailAt(const std::string& path, uint64_t offset, const std::string& what) {
  throw std::runtime_error("McapReader: '" + path + "' at byte offset " + std::to_string(offset) +
                           ": " + what);
}

std::string Hex(uint64_t value) {
  std::ostringstream s;
  s << "0x" << std::hex << value;
  return s.str();
}

uint32_t Crc32(uint32_t crc, const uint8_t* data, size_t size) {
  return static_cast<uint32_t>(crc32_z(crc, data, size));
}

// Bounds-checked little-endian decoder over one record's content. Offsets in
// errors are absolute file offsets (chunks are uncompressed, so a record
// inside a chunk has an exact file offset too).
class FieldReader {
 public:
  FieldReader(const std::string& path, const uint8_t* data, uint64_t size, uint64_t file_offset)
      : path_(path), data_(data), size_(size), file_offset_(file_offset) {}

  uint8_t U8(const char* field) { return static_cast<uint8_t>(Le(1, field)); }
  uint16_t U16(const char* field) { return static_cast<uint16_t>(Le(2, field)); }
  uint32_t U32(const char* field) { return static_cast<uint32_t>(Le(4, field)); }
  uint64_t U64(const char* field) { return Le(8, field); }

  // u32 byte length + bytes (MCAP String, and the Schema's data field).
  std::string String(const char* field) {
    const uint32_t length = U32(field);
    Need(length, field);
    std::string s(reinterpret_cast<const char*>(data_ + pos_), length);
    pos_ += length;
    return s;
  }

  // u32 byte length, then that many bytes as a nested reader (Map, Array).
  FieldReader Sub(const char* field) {
    const uint32_t length = U32(field);
    Need(length, field);
    FieldReader sub(path_, data_ + pos_, length, file_offset_ + pos_);
    pos_ += length;
    return sub;
  }

  std::map<std::string, std::string> StringMap(const char* field) {
    FieldReader entries = Sub(field);
    std::map<std::string, std::string> map;
    while (entries.remaining() > 0) {
      const uint64_t at = entries.file_offset();
      std::string key = entries.String(field);
      if (!map.emplace(std::move(key), entries.String(field)).second) {
        FailAt(path_, at, std::string("duplicate key in ") + field);
      }
    }
    return map;
  }

  std::map<uint16_t, uint64_t> U16U64Map(const char* field) {
    FieldReader entries = Sub(field);
    std::map<uint16_t, uint64_t> map;
    while (entries.remaining() > 0) {
      const uint64_t at = entries.file_offset();
      const uint16_t key = entries.U16(field);
      if (!map.emplace(key, entries.U64(field)).second) {
        FailAt(path_, at, std::string("duplicate key ") + std::to_string(key) + " in " + field);
      }
    }
    return map;
  }

  const uint8_t* current() const { return data_ + pos_; }
  uint64_t remaining() const { return size_ - pos_; }
  uint64_t file_offset() const { return file_offset_ + pos_; }
  void Skip(uint64_t n, const char* field) {
    Need(n, field);
    pos_ += n;
  }

 private:
  void Need(uint64_t n, const char* field) const {
    if (remaining() < n) {
      FailAt(path_, file_offset(),
             std::string("record truncated: ") + field + " needs " + std::to_string(n) +
                 " bytes but only " + std::to_string(remaining()) + " remain in the record");
    }
  }
  uint64_t Le(int size, const char* field) {
    Need(size, field);
    uint64_t v = 0;
    for (int i = 0; i < size; ++i) v |= static_cast<uint64_t>(data_[pos_ + i]) << (8 * i);
    pos_ += size;
    return v;
  }

  const std::string& path_;
  const uint8_t* data_;
  uint64_t size_;
  uint64_t file_offset_;
  uint64_t pos_ = 0;
};

// Random-access reads with short-read detection.
class File {
 public:
  explicit File(const std::string& path) : path_(path), in_(path, std::ios::binary) {
    if (!in_) FailAt(path, 0, std::string("cannot open for reading: ") + std::strerror(errno));
    in_.seekg(0, std::ios::end);
    size_ = static_cast<uint64_t>(in_.tellg());
  }
  uint64_t size() const { return size_; }
  std::vector<uint8_t> Read(uint64_t offset, uint64_t size) {
    if (offset > size_ || size > size_ - offset) {
      FailAt(path_, offset,
             "reading " + std::to_string(size) + " bytes runs past the end of the " +
                 std::to_string(size_) + "-byte file");
    }
    std::vector<uint8_t> bytes(size);
    in_.seekg(static_cast<std::streamoff>(offset));
    in_.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(size));
    if (!in_) FailAt(path_, offset, "read error");
    return bytes;
  }

 private:
  const std::string& path_;
  std::ifstream in_;
  uint64_t size_ = 0;
};

McapSchema ParseSchema(FieldReader& r) {
  McapSchema s;
  s.id = r.U16("schema id");
  s.name = r.String("schema name");
  s.encoding = r.String("schema encoding");
  s.data = r.String("schema data");
  return s;
}

McapChannel ParseChannel(FieldReader& r) {
  McapChannel c;
  c.id = r.U16("channel id");
  c.schema_id = r.U16("channel schema_id");
  c.topic = r.String("channel topic");
  c.message_encoding = r.String("channel message_encoding");
  c.metadata = r.StringMap("channel metadata");
  return c;
}

}  // namespace

// What one pass over the data section found; the summary is checked against it.
struct McapReader::ScanResult {
  struct Chunk {
    uint64_t offset = 0, length = 0;
    uint64_t start_time_ns = 0, end_time_ns = 0, records_size = 0;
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

void McapReader::Fail(uint64_t offset, const std::string& what) const {
  FailAt(path_, offset, what);
}

McapReader::McapReader(std::string path, McapReaderOptions options)
    : path_(std::move(path)), options_(options) {
  File file(path_);
  file_size_ = file.size();
  constexpr uint64_t kFooterRecordSize = kMcapRecordPrefixSize + kMcapFooterContentSize;
  const uint64_t min_size = 2 * kMcapMagic.size() + kMcapRecordPrefixSize + kFooterRecordSize;
  if (file_size_ < min_size) {
    Fail(0, "file of " + std::to_string(file_size_) + " bytes is too short for MCAP (at least " +
                std::to_string(min_size) + ": magic, Header, Footer, magic)");
  }
  const auto magic_matches = [](const std::vector<uint8_t>& bytes) {
    return std::equal(kMcapMagic.begin(), kMcapMagic.end(), bytes.begin());
  };
  if (!magic_matches(file.Read(0, kMcapMagic.size()))) {
    Fail(0, "expected the MCAP magic 89 4D 43 41 50 30 0D 0A");
  }
  const uint64_t trailing_magic_offset = file_size_ - kMcapMagic.size();
  if (!magic_matches(file.Read(trailing_magic_offset, kMcapMagic.size()))) {
    Fail(trailing_magic_offset, "expected the trailing MCAP magic (file truncated?)");
  }

  // Footer: fixed size, directly before the trailing magic.
  footer_offset_ = trailing_magic_offset - kFooterRecordSize;
  const std::vector<uint8_t> footer = file.Read(footer_offset_, kFooterRecordSize);
  FieldReader f(path_, footer.data(), footer.size(), footer_offset_);
  const uint8_t footer_op = f.U8("footer opcode");
  const uint64_t footer_length = f.U64("footer length");
  if (footer_op != static_cast<uint8_t>(McapOp::kFooter) ||
      footer_length != kMcapFooterContentSize) {
    Fail(footer_offset_, "expected a Footer record (opcode 0x02, length 20), found opcode " +
                             Hex(footer_op) + " length " + std::to_string(footer_length));
  }
  summary_start_ = f.U64("summary_start");
  summary_offset_start_ = f.U64("summary_offset_start");
  summary_crc_ = f.U32("summary_crc");
  const uint64_t data_start = kMcapMagic.size();
  if ((summary_start_ != 0 && (summary_start_ <= data_start || summary_start_ > footer_offset_)) ||
      (summary_offset_start_ != 0 &&
       (summary_offset_start_ < summary_start_ || summary_offset_start_ > footer_offset_))) {
    Fail(footer_offset_ + kMcapRecordPrefixSize,
         "footer offsets summary_start " + std::to_string(summary_start_) +
             " / summary_offset_start " + std::to_string(summary_offset_start_) +
             " are not within the file before the footer at " + std::to_string(footer_offset_));
  }

  ScanResult scan;
  ScanDataSection({}, scan);
  header_ = scan.header;
  schemas_ = scan.schemas;
  channels_ = scan.channels;
  metadata_ = scan.metadata;
  message_count_ = scan.message_count;
  chunk_count_ = scan.chunks.size();
  message_index_count_ = scan.message_index_count;
  ReadSummary(scan);
}

void McapReader::ScanDataSection(const std::function<void(const McapMessage&)>& on_message,
                                 ScanResult& result) const {
  File file(path_);
  const uint64_t data_limit =
      summary_start_ != 0 ? summary_start_
                          : (summary_offset_start_ != 0 ? summary_offset_start_ : footer_offset_);
  uint32_t crc = Crc32(0, kMcapMagic.data(), kMcapMagic.size());

  // The chunk whose MessageIndex records may follow: its messages by offset
  // within the chunk records, and which channels have been indexed so far.
  struct OpenChunk {
    size_t chunk = 0;
    std::map<uint64_t, std::pair<uint16_t, uint64_t>> messages;  // offset -> (channel, log_time)
    std::map<uint16_t, uint64_t> channel_counts;
  };
  std::optional<OpenChunk> open_chunk;
  // A chunk followed by some MessageIndex records must have one per channel.
  const auto close_chunk = [&](uint64_t at) {
    if (!open_chunk) return;
    const auto& indexed = result.chunks[open_chunk->chunk].message_index_offsets;
    if (!indexed.empty()) {
      for (const auto& [channel_id, count] : open_chunk->channel_counts) {
        if (indexed.count(channel_id) == 0) {
          Fail(at, "chunk at " + std::to_string(result.chunks[open_chunk->chunk].offset) +
                       " has messages on channel " + std::to_string(channel_id) +
                       " but no MessageIndex record for it");
        }
      }
    }
    open_chunk.reset();
  };

  const auto handle_schema = [&](FieldReader& r, uint64_t at) {
    McapSchema s = ParseSchema(r);
    if (s.id == 0) Fail(at, "schema id 0 is invalid");
    const auto [it, inserted] = result.schemas.emplace(s.id, s);
    if (!inserted && !(it->second == s))
      Fail(at, "schema " + std::to_string(s.id) + " redefined differently");
  };
  const auto handle_channel = [&](FieldReader& r, uint64_t at) {
    McapChannel c = ParseChannel(r);
    if (c.schema_id != 0 && result.schemas.count(c.schema_id) == 0) {
      Fail(at, "channel " + std::to_string(c.id) + " refers to schema " +
                   std::to_string(c.schema_id) + ", which has not appeared before it");
    }
    const auto [it, inserted] = result.channels.emplace(c.id, c);
    if (!inserted && !(it->second == c))
      Fail(at, "channel " + std::to_string(c.id) + " redefined differently");
  };
  const auto handle_message = [&](FieldReader& r, uint64_t at) {
    McapMessage m;
    m.channel_id = r.U16("message channel_id");
    m.sequence = r.U32("message sequence");
    m.log_time_ns = r.U64("message log_time");
    m.publish_time_ns = r.U64("message publish_time");
    if (result.channels.count(m.channel_id) == 0) {
      Fail(at, "message on channel " + std::to_string(m.channel_id) +
                   ", which has not appeared before it");
    }
    result.message_start_time_ns = result.message_count == 0
                                       ? m.log_time_ns
                                       : std::min(result.message_start_time_ns, m.log_time_ns);
    result.message_end_time_ns = result.message_count == 0
                                     ? m.log_time_ns
                                     : std::max(result.message_end_time_ns, m.log_time_ns);
    ++result.message_count;
    ++result.channel_message_counts[m.channel_id];
    if (on_message) {
      m.data.assign(r.current(), r.current() + r.remaining());
      on_message(m);
    }
    return m;
  };

  uint64_t pos = kMcapMagic.size();
  bool seen_data_end = false;
  while (pos < data_limit && !seen_data_end) {
    if (data_limit - pos < kMcapRecordPrefixSize) {
      Fail(pos,
           "record header runs past the end of the data section at " + std::to_string(data_limit));
    }
    const std::vector<uint8_t> prefix = file.Read(pos, kMcapRecordPrefixSize);
    FieldReader p(path_, prefix.data(), prefix.size(), pos);
    const uint8_t op = p.U8("opcode");
    const uint64_t length = p.U64("record length");
    if (length > options_.max_record_bytes) {
      Fail(pos, "record length " + std::to_string(length) + " exceeds the limit of " +
                    std::to_string(options_.max_record_bytes) + " bytes (corrupt length field?)");
    }
    if (length > data_limit - pos - kMcapRecordPrefixSize) {
      Fail(pos, "record (opcode " + Hex(op) + ") of length " + std::to_string(length) +
                    " runs past the end of the data section at " + std::to_string(data_limit) +
                    " (file truncated or corrupt?)");
    }
    const uint64_t content_offset = pos + kMcapRecordPrefixSize;
    const std::vector<uint8_t> content = file.Read(content_offset, length);
    FieldReader r(path_, content.data(), content.size(), content_offset);
    if (op != static_cast<uint8_t>(McapOp::kMessageIndex)) close_chunk(pos);

    if (pos == kMcapMagic.size()) {
      if (op != static_cast<uint8_t>(McapOp::kHeader)) {
        Fail(pos, "expected the Header record (opcode 0x01) first, found opcode " + Hex(op));
      }
      result.header.profile = r.String("header profile");
      result.header.library = r.String("header library");
    } else {
      switch (static_cast<McapOp>(op)) {
        case McapOp::kSchema:
          handle_schema(r, pos);
          break;
        case McapOp::kChannel:
          handle_channel(r, pos);
          break;
        case McapOp::kMessage:
          handle_message(r, pos);
          break;
        case McapOp::kChunk: {
          ScanResult::Chunk chunk;
          chunk.offset = pos;
          chunk.length = kMcapRecordPrefixSize + length;
          chunk.start_time_ns = r.U64("chunk message_start_time");
          chunk.end_time_ns = r.U64("chunk message_end_time");
          const uint64_t uncompressed_size = r.U64("chunk uncompressed_size");
          const uint32_t uncompressed_crc = r.U32("chunk uncompressed_crc");
          const std::string compression = r.String("chunk compression");
          chunk.records_size = r.U64("chunk records length");
          const uint64_t records_offset = r.file_offset();
          if (!compression.empty()) {
            Fail(pos, "chunk compression '" + compression + "' is not supported; expected \"\"");
          }
          if (chunk.records_size > r.remaining() || uncompressed_size != chunk.records_size) {
            Fail(records_offset, "chunk records length " + std::to_string(chunk.records_size) +
                                     ", uncompressed_size " + std::to_string(uncompressed_size) +
                                     " and the " + std::to_string(r.remaining()) +
                                     " bytes left in the record must agree");
          }
          const uint8_t* records = r.current();
          if (uncompressed_crc != 0) {
            const uint32_t actual = Crc32(0, records, chunk.records_size);
            if (actual != uncompressed_crc) {
              Fail(records_offset, "chunk CRC " + Hex(actual) + " does not match the stored " +
                                       Hex(uncompressed_crc));
            }
          }
          OpenChunk open{result.chunks.size(), {}, {}};
          uint64_t inner = 0;
          while (inner < chunk.records_size) {
            const uint64_t at = records_offset + inner;
            FieldReader ip(path_, records + inner, chunk.records_size - inner, at);
            const uint8_t inner_op = ip.U8("chunk record opcode");
            const uint64_t inner_length = ip.U64("chunk record length");
            if (inner_length > ip.remaining()) {
              Fail(at, "record in chunk of length " + std::to_string(inner_length) +
                           " runs past the end of the chunk records");
            }
            FieldReader ir(path_, ip.current(), inner_length, at + kMcapRecordPrefixSize);
            switch (static_cast<McapOp>(inner_op)) {
              case McapOp::kSchema:
                handle_schema(ir, at);
                break;
              case McapOp::kChannel:
                handle_channel(ir, at);
                break;
              case McapOp::kMessage: {
                const McapMessage m = handle_message(ir, at);
                if (m.log_time_ns < chunk.start_time_ns || m.log_time_ns > chunk.end_time_ns) {
                  Fail(at, "message log_time " + std::to_string(m.log_time_ns) +
                               " outside the chunk's [" + std::to_string(chunk.start_time_ns) +
                               ", " + std::to_string(chunk.end_time_ns) + "]");
                }
                open.messages[inner] = {m.channel_id, m.log_time_ns};
                ++open.channel_counts[m.channel_id];
                break;
              }
              default:
                Fail(at, "opcode " + Hex(inner_op) +
                             " inside a chunk; expected Schema, Channel or Message");
            }
            inner += kMcapRecordPrefixSize + inner_length;
          }
          result.chunks.push_back(chunk);
          open_chunk = std::move(open);
          break;
        }
        case McapOp::kMessageIndex: {
          if (!open_chunk) Fail(pos, "MessageIndex record not directly after a Chunk");
          ScanResult::Chunk& chunk = result.chunks[open_chunk->chunk];
          const uint16_t channel_id = r.U16("message index channel_id");
          if (!chunk.message_index_offsets.emplace(channel_id, pos).second) {
            Fail(pos, "second MessageIndex for channel " + std::to_string(channel_id));
          }
          FieldReader entries = r.Sub("message index records");
          uint64_t count = 0;
          while (entries.remaining() > 0) {
            const uint64_t at = entries.file_offset();
            const uint64_t log_time_ns = entries.U64("message index log_time");
            const uint64_t offset = entries.U64("message index offset");
            const auto it = open_chunk->messages.find(offset);
            if (it == open_chunk->messages.end() || it->second.first != channel_id ||
                it->second.second != log_time_ns) {
              Fail(at, "message index entry (log_time " + std::to_string(log_time_ns) +
                           ", offset " + std::to_string(offset) +
                           ") does not point to a message "
                           "of channel " +
                           std::to_string(channel_id) + " in the preceding chunk");
            }
            ++count;
          }
          if (count != open_chunk->channel_counts[channel_id]) {
            Fail(pos, "message index of channel " + std::to_string(channel_id) + " lists " +
                          std::to_string(count) + " messages, the chunk holds " +
                          std::to_string(open_chunk->channel_counts[channel_id]));
          }
          chunk.message_index_length += kMcapRecordPrefixSize + length;
          ++result.message_index_count;
          break;
        }
        case McapOp::kMetadata: {
          McapMetadata m;
          m.name = r.String("metadata name");
          m.entries = r.StringMap("metadata entries");
          result.metadata_records[pos] = {kMcapRecordPrefixSize + length, m.name};
          result.metadata.push_back(std::move(m));
          break;
        }
        case McapOp::kAttachment:
          ++result.attachment_count;  // counted only: the bench writes none
          break;
        case McapOp::kDataEnd: {
          const uint32_t stored = r.U32("data_section_crc");
          if (stored != 0 && stored != crc) {
            Fail(pos, "data section CRC " + Hex(crc) + " does not match the stored " + Hex(stored));
          }
          seen_data_end = true;
          break;
        }
        case McapOp::kHeader:
        case McapOp::kFooter:
        case McapOp::kChunkIndex:
        case McapOp::kAttachmentIndex:
        case McapOp::kStatistics:
        case McapOp::kMetadataIndex:
        case McapOp::kSummaryOffset:
          Fail(pos, "opcode " + Hex(op) + " is not allowed in the data section");
        default:
          if (op == 0) Fail(pos, "opcode 0x00 is invalid (corrupt data?)");
          break;  // unknown or private (>= 0x80) records are skipped, as the spec asks
      }
    }
    crc = Crc32(crc, prefix.data(), prefix.size());
    crc = Crc32(crc, content.data(), content.size());
    pos = content_offset + length;
  }
  if (!seen_data_end) Fail(pos, "no DataEnd record before the summary or footer");
  if (pos != data_limit) {
    Fail(pos, "data section ends here, but the footer puts the next section at " +
                  std::to_string(data_limit));
  }
}

void McapReader::ReadSummary(const ScanResult& scan) {
  if (summary_start_ == 0) {
    if (summary_offset_start_ != 0)
      Fail(footer_offset_, "summary offsets without a summary section");
    return;
  }
  File file(path_);
  // Summary + summary offsets + the footer fields the summary CRC covers.
  const uint64_t crc_end = footer_offset_ + kMcapRecordPrefixSize + 16;
  if (crc_end - summary_start_ > options_.max_record_bytes) {
    Fail(summary_start_, "summary section of " + std::to_string(crc_end - summary_start_) +
                             " bytes exceeds the limit of " +
                             std::to_string(options_.max_record_bytes) +
                             " bytes (corrupt summary_start?)");
  }
  const std::vector<uint8_t> bytes = file.Read(summary_start_, crc_end - summary_start_);
  if (summary_crc_ != 0) {
    const uint32_t actual = Crc32(0, bytes.data(), bytes.size());
    if (actual != summary_crc_) {
      Fail(footer_offset_ + kMcapRecordPrefixSize + 16,
           "summary CRC " + Hex(actual) + " does not match the stored " + Hex(summary_crc_));
    }
  }

  const uint64_t summary_end = summary_offset_start_ != 0 ? summary_offset_start_ : footer_offset_;
  std::map<uint8_t, std::pair<uint64_t, uint64_t>> groups;  // opcode -> (start, length)
  uint8_t current_group = 0;
  uint64_t pos = summary_start_;
  // Iterates the records in [begin, end) of 'bytes', calling handle(op, reader, offset).
  const auto for_each_record = [&](uint64_t begin, uint64_t end, const auto& handle) {
    for (pos = begin; pos < end;) {
      FieldReader p(path_, bytes.data() + (pos - summary_start_), end - pos, pos);
      const uint8_t op = p.U8("opcode");
      const uint64_t length = p.U64("record length");
      if (length > p.remaining()) {
        Fail(pos, "record (opcode " + Hex(op) + ") of length " + std::to_string(length) +
                      " runs past the end of its section at " + std::to_string(end));
      }
      FieldReader r(path_, p.current(), length, pos + kMcapRecordPrefixSize);
      handle(op, r, kMcapRecordPrefixSize + length);
      pos += kMcapRecordPrefixSize + length;
    }
  };

  std::set<uint64_t> indexed_chunks;
  std::set<uint16_t> summary_channels;
  uint64_t metadata_index_count = 0;
  for_each_record(
      summary_start_, summary_end, [&](uint8_t op, FieldReader& r, uint64_t record_length) {
        if (op != current_group) {
          if (groups.count(op) != 0)
            Fail(pos, "summary records are not grouped by opcode (" + Hex(op) + ")");
          groups[op] = {pos, 0};
          current_group = op;
        }
        groups[op].second += record_length;
        switch (static_cast<McapOp>(op)) {
          case McapOp::kSchema: {
            const McapSchema s = ParseSchema(r);
            const auto it = scan.schemas.find(s.id);
            if (it == scan.schemas.end() || !(it->second == s)) {
              Fail(pos, "summary schema " + std::to_string(s.id) +
                            " is not a copy of a data-section schema");
            }
            break;
          }
          case McapOp::kChannel: {
            const McapChannel c = ParseChannel(r);
            const auto it = scan.channels.find(c.id);
            if (it == scan.channels.end() || !(it->second == c)) {
              Fail(pos, "summary channel " + std::to_string(c.id) +
                            " is not a copy of a data-section channel");
            }
            summary_channels.insert(c.id);
            break;
          }
          case McapOp::kStatistics: {
            if (statistics_) Fail(pos, "second Statistics record");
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
            const auto expect = [&](const char* what, uint64_t stored, uint64_t actual) {
              if (stored != actual) {
                Fail(pos, std::string("statistics ") + what + " is " + std::to_string(stored) +
                              ", the data section has " + std::to_string(actual));
              }
            };
            expect("message_count", s.message_count, scan.message_count);
            expect("schema_count", s.schema_count, scan.schemas.size());
            expect("channel_count", s.channel_count, scan.channels.size());
            expect("attachment_count", s.attachment_count, scan.attachment_count);
            expect("metadata_count", s.metadata_count, scan.metadata.size());
            expect("chunk_count", s.chunk_count, scan.chunks.size());
            expect("message_start_time", s.message_start_time_ns, scan.message_start_time_ns);
            expect("message_end_time", s.message_end_time_ns, scan.message_end_time_ns);
            if (!s.channel_message_counts.empty() &&
                s.channel_message_counts != scan.channel_message_counts) {
              Fail(
                  pos,
                  "statistics channel_message_counts differ from the messages in the data section");
            }
            statistics_ = s;
            break;
          }
          case McapOp::kChunkIndex: {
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
            const ScanResult::Chunk* chunk = nullptr;
            for (const ScanResult::Chunk& candidate : scan.chunks) {
              if (candidate.offset == c.chunk_start_offset) chunk = &candidate;
            }
            if (chunk == nullptr) {
              Fail(pos, "chunk index points to offset " + std::to_string(c.chunk_start_offset) +
                            ", where no Chunk record starts");
            }
            if (c.chunk_length != chunk->length ||
                c.message_start_time_ns != chunk->start_time_ns ||
                c.message_end_time_ns != chunk->end_time_ns || !c.compression.empty() ||
                c.compressed_size != chunk->records_size ||
                c.uncompressed_size != chunk->records_size ||
                c.message_index_length != chunk->message_index_length ||
                (!c.message_index_offsets.empty() &&
                 c.message_index_offsets != chunk->message_index_offsets)) {
              Fail(pos,
                   "chunk index for the chunk at " + std::to_string(c.chunk_start_offset) +
                       " disagrees with the chunk or its message indexes (length, times, sizes, "
                       "compression or message index offsets)");
            }
            indexed_chunks.insert(c.chunk_start_offset);
            chunk_indexes_.push_back(std::move(c));
            break;
          }
          case McapOp::kMetadataIndex: {
            const uint64_t offset = r.U64("metadata index offset");
            const uint64_t length = r.U64("metadata index length");
            const std::string name = r.String("metadata index name");
            const auto it = scan.metadata_records.find(offset);
            if (it == scan.metadata_records.end() || it->second.first != length ||
                it->second.second != name) {
              Fail(pos, "metadata index ('" + name + "' at " + std::to_string(offset) +
                            ") does not match a Metadata record");
            }
            ++metadata_index_count;
            break;
          }
          case McapOp::kAttachmentIndex:
            break;  // attachments are not validated (the bench writes none)
          default:
            Fail(pos, "opcode " + Hex(op) + " is not allowed in the summary section");
        }
      });

  if (!chunk_indexes_.empty()) {
    if (indexed_chunks.size() != scan.chunks.size()) {
      Fail(summary_start_, std::to_string(scan.chunks.size()) + " chunks but " +
                               std::to_string(indexed_chunks.size()) + " chunk indexes");
    }
    for (const auto& [id, channel] : scan.channels) {
      if (summary_channels.count(id) == 0) {
        Fail(summary_start_,
             "indexed file without a summary copy of channel " + std::to_string(id));
      }
    }
  }
  if (metadata_index_count != 0 && metadata_index_count != scan.metadata.size()) {
    Fail(summary_start_, std::to_string(scan.metadata.size()) + " metadata records but " +
                             std::to_string(metadata_index_count) + " metadata indexes");
  }

  if (summary_offset_start_ == 0) return;
  std::set<uint8_t> offset_groups;
  for_each_record(summary_offset_start_, footer_offset_, [&](uint8_t op, FieldReader& r, uint64_t) {
    if (op != static_cast<uint8_t>(McapOp::kSummaryOffset)) {
      Fail(pos, "expected a Summary Offset record (opcode 0x0e), found " + Hex(op));
    }
    McapSummaryOffset s;
    s.group_opcode = r.U8("summary offset group_opcode");
    s.group_start = r.U64("summary offset group_start");
    s.group_length = r.U64("summary offset group_length");
    const auto it = groups.find(s.group_opcode);
    if (it == groups.end() || it->second != std::make_pair(s.group_start, s.group_length) ||
        !offset_groups.insert(s.group_opcode).second) {
      Fail(pos, "summary offset for opcode " + Hex(s.group_opcode) +
                    " does not match the group's position in the summary section");
    }
    summary_offsets_.push_back(s);
  });
}

const McapChannel& McapReader::ChannelByTopic(const std::string& topic) const {
  const McapChannel* found = nullptr;
  for (const auto& [id, channel] : channels_) {
    if (channel.topic != topic) continue;
    if (found != nullptr)
      throw std::runtime_error("McapReader: '" + path_ + "' has several channels on '" + topic +
                               "'");
    found = &channel;
  }
  if (found == nullptr)
    throw std::runtime_error("McapReader: '" + path_ + "' has no channel on '" + topic + "'");
  return *found;
}

void McapReader::ForEachMessage(const std::function<void(const McapMessage&)>& on_message) const {
  ScanResult scan;
  ScanDataSection(on_message, scan);
}

std::vector<McapMessage> McapReader::ReadMessages(const std::string& topic) const {
  const uint16_t channel_id = ChannelByTopic(topic).id;
  std::vector<McapMessage> messages;
  ForEachMessage([&](const McapMessage& m) {
    if (m.channel_id == channel_id) messages.push_back(m);
  });
  return messages;
}

}  // namespace wb
