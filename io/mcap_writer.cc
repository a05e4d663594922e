#include "io/mcap_writer.h"

#include <zlib.h>

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "common/fields.h"
#include "io/internal/mcap_compression.h"
#include "io/internal/mcap_format.h"

namespace wb {
namespace {

using internal::McapOp;

// Little-endian MCAP field encoder ([mcap-spec: Serialization]: String = u32 length + bytes, Map =
// u32 byte length + entries).
class FieldBuffer {
 public:
  FieldBuffer& U8(uint8_t v) {
    bytes_.push_back(static_cast<char>(v));
    return *this;
  }
  FieldBuffer& U16(uint16_t v) { return Le(v, 2); }
  FieldBuffer& U32(uint32_t v) { return Le(v, 4); }
  FieldBuffer& U64(uint64_t v) { return Le(v, 8); }
  FieldBuffer& String(std::string_view s) {
    U32(Length32(s.size()));
    bytes_.append(s);
    return *this;
  }
  FieldBuffer& Raw(std::string_view s) {
    bytes_.append(s);
    return *this;
  }
  FieldBuffer& StringMap(const std::map<std::string, std::string>& map) {
    FieldBuffer entries;
    for (const auto& [key, value] : map) entries.String(key).String(value);
    return String(entries.str());  // u32 byte length + entries
  }
  const std::string& str() const { return bytes_; }

  static uint32_t Length32(size_t size) {
    if (size > std::numeric_limits<uint32_t>::max()) {
      throw std::runtime_error("McapWriter: field of " + std::to_string(size) +
                               " bytes exceeds the uint32 length prefix");
    }
    return static_cast<uint32_t>(size);
  }

 private:
  FieldBuffer& Le(uint64_t v, int size) {
    for (int i = 0; i < size; ++i) bytes_.push_back(static_cast<char>(v >> (8 * i)));
    return *this;
  }
  std::string bytes_;
};

// <opcode u8><content length u64><content>.
std::string Record(McapOp op, const std::string& content) {
  FieldBuffer record;
  record.U8(static_cast<uint8_t>(op)).U64(content.size()).Raw(content);
  return record.str();
}

uint32_t Crc32(uint32_t crc, const std::string& bytes) {
  // zlib's crc32 is the CRC-32 MCAP specifies [mcap-spec: File Structure, Records].
  return static_cast<uint32_t>(
      crc32_z(crc, reinterpret_cast<const Bytef*>(bytes.data()), bytes.size()));
}

}  // namespace

bool McapWriterOptions::IsValid(std::string* why) const {
  return Require(!library.empty(),
                 "library must name the writing program and its version, e.g. "
                 "\"whiskerbench 0.1.0\", got \"\"",
                 why) &&
         Require(chunk_size_bytes > 0, "chunk_size_bytes must be positive, got 0", why) &&
         Require(internal::IsKnownMcapCompression(compression),
                 "compression must be \"zstd\", \"lz4\" or \"\" (none), got \"" + compression + "\"",
                 why);
}

McapWriter::McapWriter(std::ostream& out, McapWriterOptions options)
    : out_(out), options_(std::move(options)) {
  // A runtime_error, as for every other misuse of the writer.
  std::string why;
  if (!options_.IsValid(&why)) throw std::runtime_error("McapWriter: " + why);
  Emit(std::string(internal::kMcapMagic.begin(), internal::kMcapMagic.end()));
  Emit(Record(McapOp::kHeader,
              FieldBuffer().String(options_.profile).String(options_.library).str()));
}

void McapWriter::CheckNotFinished(const char* caller) const {
  if (finished_) throw std::runtime_error(std::string("McapWriter::") + caller + " after Finish()");
}

uint16_t McapWriter::AddSchema(std::string_view name, std::string_view encoding,
                               std::string_view data) {
  CheckNotFinished("AddSchema");
  if (schemas_.size() >= std::numeric_limits<uint16_t>::max()) {
    throw std::runtime_error("McapWriter::AddSchema: more than 65535 schemas");
  }
  schemas_.push_back({std::string(name), std::string(encoding), std::string(data)});
  return static_cast<uint16_t>(schemas_.size());
}

uint16_t McapWriter::AddChannel(uint16_t schema_id, std::string_view topic,
                                std::string_view message_encoding,
                                const std::map<std::string, std::string>& metadata) {
  CheckNotFinished("AddChannel");
  if (schema_id > schemas_.size()) {
    throw std::runtime_error("McapWriter::AddChannel: topic '" + std::string(topic) +
                             "' refers to schema id " + std::to_string(schema_id) +
                             ", expected 0 or an id returned by AddSchema");
  }
  // Channel id 0 is valid in MCAP, but starting at 1 like schemas keeps ids
  // readable; 65535 channels is far beyond the bench's needs.
  if (channels_.size() >= std::numeric_limits<uint16_t>::max()) {
    throw std::runtime_error("McapWriter::AddChannel: more than 65535 channels");
  }
  channels_.push_back({schema_id, std::string(topic), std::string(message_encoding), metadata});
  return static_cast<uint16_t>(channels_.size());
}

std::string McapWriter::SchemaRecord(uint16_t id) const {
  const Schema& s = schemas_[id - 1];
  FieldBuffer content;
  content.U16(id).String(s.name).String(s.encoding).String(s.data);
  return Record(McapOp::kSchema, content.str());
}

std::string McapWriter::ChannelRecord(uint16_t id) const {
  const Channel& c = channels_[id - 1];
  FieldBuffer content;
  content.U16(id).U16(c.schema_id).String(c.topic).String(c.message_encoding).StringMap(c.metadata);
  return Record(McapOp::kChannel, content.str());
}

void McapWriter::Write(uint16_t channel_id, uint32_t sequence, uint64_t log_time_ns,
                       uint64_t publish_time_ns, const uint8_t* data, size_t size) {
  CheckNotFinished("Write");
  if (channel_id == 0 || channel_id > channels_.size()) {
    throw std::runtime_error("McapWriter::Write: unknown channel id " + std::to_string(channel_id) +
                             ", expected an id returned by AddChannel");
  }
  // Schema and Channel go into the chunk before the first message that uses
  // them, so a streaming reader can decode every chunk it reaches.
  Channel& channel = channels_[channel_id - 1];
  if (!channel.written) {
    if (channel.schema_id != 0 && !schemas_[channel.schema_id - 1].written) {
      chunk_records_ += SchemaRecord(channel.schema_id);
      schemas_[channel.schema_id - 1].written = true;
    }
    chunk_records_ += ChannelRecord(channel_id);
    channel.written = true;
  }

  const bool chunk_empty = chunk_message_index_.empty();
  chunk_start_time_ns_ = chunk_empty ? log_time_ns : std::min(chunk_start_time_ns_, log_time_ns);
  chunk_end_time_ns_ = chunk_empty ? log_time_ns : std::max(chunk_end_time_ns_, log_time_ns);
  chunk_message_index_[channel_id].emplace_back(log_time_ns, chunk_records_.size());

  FieldBuffer content;
  content.U16(channel_id).U32(sequence).U64(log_time_ns).U64(publish_time_ns);
  content.Raw(std::string_view(reinterpret_cast<const char*>(data), size));
  chunk_records_ += Record(McapOp::kMessage, content.str());

  message_start_time_ns_ =
      message_count_ == 0 ? log_time_ns : std::min(message_start_time_ns_, log_time_ns);
  message_end_time_ns_ =
      message_count_ == 0 ? log_time_ns : std::max(message_end_time_ns_, log_time_ns);
  ++message_count_;
  ++channel_message_counts_[channel_id];

  if (chunk_records_.size() >= options_.chunk_size_bytes) FlushChunk();
}

void McapWriter::FlushChunk() {
  if (chunk_records_.empty()) return;
  const uint64_t chunk_start_offset = offset_;
  // Size and CRC are of the uncompressed records [mcap-spec: Chunk (op=0x06)].
  const std::string compressed = options_.compression.empty()
                                     ? chunk_records_
                                     : internal::CompressMcapChunk(options_.compression, chunk_records_);
  FieldBuffer chunk;
  chunk.U64(chunk_start_time_ns_).U64(chunk_end_time_ns_).U64(chunk_records_.size());
  chunk.U32(Crc32(0, chunk_records_)).String(options_.compression);
  chunk.U64(compressed.size()).Raw(compressed);
  const std::string chunk_record = Record(McapOp::kChunk, chunk.str());
  Emit(chunk_record);

  // One MessageIndex per channel in the chunk, right after it [mcap-spec: Records, Summary Section].
  FieldBuffer message_index_offsets;
  const uint64_t message_index_start = offset_;
  for (const auto& [channel_id, entries] : chunk_message_index_) {
    message_index_offsets.U16(channel_id).U64(offset_);
    FieldBuffer tuples;
    for (const auto& [log_time_ns, record_offset] : entries)
      tuples.U64(log_time_ns).U64(record_offset);
    Emit(Record(McapOp::kMessageIndex, FieldBuffer().U16(channel_id).String(tuples.str()).str()));
  }

  FieldBuffer index;
  index.U64(chunk_start_time_ns_).U64(chunk_end_time_ns_).U64(chunk_start_offset);
  index.U64(chunk_record.size()).String(message_index_offsets.str());
  index.U64(offset_ - message_index_start).String(options_.compression);
  index.U64(compressed.size()).U64(chunk_records_.size());
  chunk_index_records_.push_back(Record(McapOp::kChunkIndex, index.str()));

  chunk_records_.clear();
  chunk_message_index_.clear();
}

void McapWriter::AddMetadata(std::string_view name,
                             const std::map<std::string, std::string>& entries) {
  CheckNotFinished("AddMetadata");
  FlushChunk();
  const uint64_t record_offset = offset_;
  const std::string record =
      Record(McapOp::kMetadata, FieldBuffer().String(name).StringMap(entries).str());
  Emit(record);
  metadata_index_records_.push_back(
      Record(McapOp::kMetadataIndex,
             FieldBuffer().U64(record_offset).U64(record.size()).String(name).str()));
}

std::string McapWriter::StatisticsRecord() const {
  FieldBuffer counts;
  for (const auto& [channel_id, count] : channel_message_counts_) counts.U16(channel_id).U64(count);
  FieldBuffer content;
  content.U64(message_count_)
      .U16(static_cast<uint16_t>(schemas_.size()))
      .U32(static_cast<uint32_t>(channels_.size()))
      .U32(0)  // attachments: none written
      .U32(static_cast<uint32_t>(metadata_index_records_.size()))
      .U32(static_cast<uint32_t>(chunk_index_records_.size()))
      .U64(message_start_time_ns_)
      .U64(message_end_time_ns_)
      .String(counts.str());
  return Record(McapOp::kStatistics, content.str());
}

void McapWriter::Emit(const std::string& bytes) {
  out_.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out_) {
    throw std::runtime_error("McapWriter: writing " + std::to_string(bytes.size()) +
                             " bytes at file offset " + std::to_string(offset_) + " failed");
  }
  offset_ += bytes.size();
  crc_ = Crc32(crc_, bytes);
}

void McapWriter::Finish() {
  CheckNotFinished("Finish");
  finished_ = true;  // also if this throws: a second attempt would duplicate records
  FlushChunk();
  // Schemas and channels without messages still go into the data section,
  // outside chunks, since summary records are copies of data-section ones.
  for (size_t id = 1; id <= schemas_.size(); ++id) {
    if (!schemas_[id - 1].written) Emit(SchemaRecord(static_cast<uint16_t>(id)));
  }
  for (size_t id = 1; id <= channels_.size(); ++id) {
    if (!channels_[id - 1].written) Emit(ChannelRecord(static_cast<uint16_t>(id)));
  }
  // crc_ has run from byte 0: the data section CRC [mcap-spec: Data End (op=0x0F)].
  Emit(Record(McapOp::kDataEnd, FieldBuffer().U32(crc_).str()));

  // Summary, grouped by opcode; Channels precede Statistics as the spec
  // requires when channel_message_counts is filled in.
  const uint64_t summary_start = offset_;
  crc_ = 0;  // from here on: the summary CRC of the Footer
  FieldBuffer summary_offsets;
  auto emit_group = [&](McapOp op, const std::vector<std::string>& records) {
    if (records.empty()) return;
    const uint64_t group_start = offset_;
    for (const std::string& record : records) Emit(record);
    summary_offsets.U8(static_cast<uint8_t>(op)).U64(group_start).U64(offset_ - group_start);
  };
  std::vector<std::string> schema_records, channel_records;
  for (size_t id = 1; id <= schemas_.size(); ++id)
    schema_records.push_back(SchemaRecord(static_cast<uint16_t>(id)));
  for (size_t id = 1; id <= channels_.size(); ++id)
    channel_records.push_back(ChannelRecord(static_cast<uint16_t>(id)));
  emit_group(McapOp::kSchema, schema_records);
  emit_group(McapOp::kChannel, channel_records);
  emit_group(McapOp::kStatistics, {StatisticsRecord()});
  emit_group(McapOp::kChunkIndex, chunk_index_records_);
  emit_group(McapOp::kMetadataIndex, metadata_index_records_);

  // Summary Offset records: one per group, each 1 + 8 + 8 content bytes.
  const uint64_t summary_offset_start = offset_;
  const std::string& groups = summary_offsets.str();
  constexpr size_t kSummaryOffsetSize = 17;
  for (size_t i = 0; i < groups.size(); i += kSummaryOffsetSize) {
    Emit(Record(McapOp::kSummaryOffset, groups.substr(i, kSummaryOffsetSize)));
  }

  // The summary CRC covers the footer's opcode, length and two offsets too.
  std::string footer = Record(
      McapOp::kFooter, FieldBuffer().U64(summary_start).U64(summary_offset_start).U32(0).str());
  const std::string footer_crc_part = footer.substr(0, footer.size() - 4);
  const uint32_t summary_crc = Crc32(crc_, footer_crc_part);
  footer = footer_crc_part + FieldBuffer().U32(summary_crc).str();
  Emit(footer);
  Emit(std::string(internal::kMcapMagic.begin(), internal::kMcapMagic.end()));

  out_.flush();
  if (!out_) {
    throw std::runtime_error("McapWriter::Finish: flushing " + std::to_string(offset_) +
                             " bytes failed");
  }
}

}  // namespace wb
