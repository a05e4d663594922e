#include "io/mcap_reader.h"

#include <algorithm>
#include <stdexcept>

#include "common/fields.h"
#include "io/internal/mcap_data_section.h"
#include "io/internal/mcap_format.h"
#include "io/internal/mcap_records.h"
#include "io/internal/mcap_summary.h"

namespace wb {
namespace {

using internal::FailAt;
using internal::kMcapFooterContentSize;
using internal::kMcapMagic;
using internal::kMcapRecordPrefixSize;
using internal::McapFile;
using internal::McapFooter;
using internal::McapOp;

constexpr uint64_t kFooterRecordSize = kMcapRecordPrefixSize + kMcapFooterContentSize;

// The leading and trailing magic around a file long enough for both.
void CheckMagic(const std::string& path, McapFile& file) {
  const uint64_t min_size = 2 * kMcapMagic.size() + kMcapRecordPrefixSize + kFooterRecordSize;
  if (file.size() < min_size) {
    FailAt(path, 0,
           "file of " + std::to_string(file.size()) + " bytes is too short for MCAP (at least " +
               std::to_string(min_size) + ": magic, Header, Footer, magic)");
  }
  const auto magic_matches = [](const std::vector<uint8_t>& bytes) {
    return std::equal(kMcapMagic.begin(), kMcapMagic.end(), bytes.begin());
  };
  if (!magic_matches(file.Read(0, kMcapMagic.size()))) {
    FailAt(path, 0, "expected the MCAP magic 89 4D 43 41 50 30 0D 0A");
  }
  const uint64_t trailing_magic_offset = file.size() - kMcapMagic.size();
  if (!magic_matches(file.Read(trailing_magic_offset, kMcapMagic.size()))) {
    FailAt(path, trailing_magic_offset, "expected the trailing MCAP magic (file truncated?)");
  }
}

// The Footer: fixed size, directly before the trailing magic.
McapFooter ReadFooter(const std::string& path, McapFile& file) {
  McapFooter footer;
  footer.offset = file.size() - kMcapMagic.size() - kFooterRecordSize;
  const std::vector<uint8_t> bytes = file.Read(footer.offset, kFooterRecordSize);
  internal::FieldReader f(path, bytes.data(), bytes.size(), footer.offset);
  const uint8_t op = f.U8("footer opcode");
  const uint64_t length = f.U64("footer length");
  if (op != static_cast<uint8_t>(McapOp::kFooter) || length != kMcapFooterContentSize) {
    FailAt(path, footer.offset,
           "expected a Footer record (opcode 0x02, length 20), found opcode " + internal::Hex(op) +
               " length " + std::to_string(length));
  }
  footer.summary_start = f.U64("summary_start");
  footer.summary_offset_start = f.U64("summary_offset_start");
  footer.summary_crc = f.U32("summary_crc");
  const uint64_t data_start = kMcapMagic.size();
  if ((footer.summary_start != 0 &&
       (footer.summary_start <= data_start || footer.summary_start > footer.offset)) ||
      (footer.summary_offset_start != 0 && (footer.summary_offset_start < footer.summary_start ||
                                            footer.summary_offset_start > footer.offset))) {
    FailAt(path, footer.offset + kMcapRecordPrefixSize,
           "footer offsets summary_start " + std::to_string(footer.summary_start) +
               " / summary_offset_start " + std::to_string(footer.summary_offset_start) +
               " are not within the file before the footer at " + std::to_string(footer.offset));
  }
  return footer;
}

}  // namespace

bool McapReaderOptions::IsValid(std::string* why) const {
  return Require(max_record_bytes > 0, "max_record_bytes must be positive, got 0", why);
}

McapReader::McapReader(std::string path, McapReaderOptions options)
    : path_(std::move(path)), options_(options) {
  std::string why;
  if (!options_.IsValid(&why)) throw std::invalid_argument("McapReader: " + why);
  McapFile file(path_);
  CheckMagic(path_, file);
  const McapFooter footer = ReadFooter(path_, file);
  data_limit_ = footer.summary_start != 0
                    ? footer.summary_start
                    : (footer.summary_offset_start != 0 ? footer.summary_offset_start : footer.offset);

  const internal::McapDataSection data =
      internal::ScanMcapDataSection(path_, data_limit_, options_.max_record_bytes, {});
  header_ = data.header;
  schemas_ = data.schemas;
  channels_ = data.channels;
  metadata_ = data.metadata;
  message_count_ = data.message_count;
  chunk_count_ = data.chunks.size();
  message_index_count_ = data.message_index_count;
  internal::McapSummary summary =
      internal::ReadMcapSummary(path_, footer, options_.max_record_bytes, data);
  statistics_ = std::move(summary.statistics);
  chunk_indexes_ = std::move(summary.chunk_indexes);
  summary_offsets_ = std::move(summary.summary_offsets);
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
  internal::ScanMcapDataSection(path_, data_limit_, options_.max_record_bytes, on_message);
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
