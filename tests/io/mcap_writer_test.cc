// McapWriter output read back with McapReader, and McapReader's validation
// of damaged files [mcap-spec: File Structure, Records, Summary Section].

#include "io/mcap_writer.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/mcap_reader.h"
#include "tests/common/per_test_directory.h"
#include "tests/io/small_mcap_file.h"

namespace wb {
namespace {

namespace fs = std::filesystem;

using testing::Payload;
using testing::WriteFileBytes;

// Uncompressed, so that the tests below find payloads and metadata in the bytes
// (compressed chunks: mcap_compression_test.cc).
std::string WriteSmallFile() { return testing::WriteSmallFile(""); }

class McapFileTest : public PerTestDirectoryTest {
 protected:
  void SetUp() override {
    PerTestDirectoryTest::SetUp();
    bytes_ = WriteSmallFile();
  }

  // Writes 'bytes' to a file and returns the McapReader error for it.
  std::string ErrorFor(const std::string& bytes) {
    const fs::path path = dir_ / "damaged.mcap";
    WriteFileBytes(path, bytes);
    try {
      McapReader reader(path.string());
      ADD_FAILURE() << "damaged file was accepted";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
      return e.what();
    }
    return "";
  }

  std::string bytes_;
};

TEST_F(McapFileTest, ReadsBackRecordsStatisticsAndIndexes) {
  const fs::path path = dir_ / "small.mcap";
  WriteFileBytes(path, bytes_);
  const McapReader reader(path.string());

  EXPECT_EQ(reader.header().profile, "ros2");
  EXPECT_EQ(reader.header().library, "mcap_writer_test");
  ASSERT_EQ(reader.schemas().size(), 2u);
  EXPECT_EQ(reader.schemas().at(2).name, "pkg/msg/B");
  EXPECT_EQ(reader.schemas().at(2).data, "string b\n");
  ASSERT_EQ(reader.channels().size(), 3u);
  EXPECT_EQ(reader.ChannelByTopic("/a").metadata.at("offered_qos_profiles"), "");
  EXPECT_EQ(reader.ChannelByTopic("/unused").schema_id, 2);
  ASSERT_EQ(reader.metadata().size(), 1u);
  EXPECT_EQ(reader.metadata()[0].name, "provenance");
  EXPECT_EQ(reader.metadata()[0].entries.at("track"), "oval");

  ASSERT_TRUE(reader.statistics().has_value());
  const McapStatistics& stats = *reader.statistics();
  EXPECT_EQ(stats.message_count, 40u);
  EXPECT_EQ(stats.schema_count, 2);
  EXPECT_EQ(stats.channel_count, 3u);
  EXPECT_EQ(stats.metadata_count, 1u);
  EXPECT_EQ(stats.message_start_time_ns, 1000u);
  EXPECT_EQ(stats.message_end_time_ns, 1195u);
  EXPECT_EQ(stats.channel_message_counts, (std::map<uint16_t, uint64_t>{{1, 20}, {2, 20}}));
  EXPECT_GT(stats.chunk_count, 2u) << "256-byte chunks: expected several";
  EXPECT_EQ(stats.chunk_count, reader.chunk_count());

  // Chunk indexes point at Chunk records and at their MessageIndex records
  // (the reader has checked these in detail; spot-check the opcodes here).
  ASSERT_EQ(reader.chunk_indexes().size(), stats.chunk_count);
  uint64_t indexed_channels = 0;
  for (const McapChunkIndex& index : reader.chunk_indexes()) {
    indexed_channels += index.message_index_offsets.size();
    ASSERT_LT(index.chunk_start_offset, bytes_.size());
    EXPECT_EQ(bytes_[index.chunk_start_offset], 0x06);
    EXPECT_EQ(index.compression, "");
    for (const auto& [channel, offset] : index.message_index_offsets) {
      ASSERT_LT(offset, bytes_.size());
      EXPECT_EQ(bytes_[offset], 0x07) << "channel " << channel;
    }
  }
  EXPECT_EQ(indexed_channels, reader.message_index_count());
  // One summary offset per group: Schema, Channel, Statistics, ChunkIndex, MetadataIndex.
  EXPECT_EQ(reader.summary_offsets().size(), 5u);

  // Messages in write order with their payloads and times.
  std::vector<McapMessage> messages;
  reader.ForEachMessage([&](const McapMessage& m) { messages.push_back(m); });
  ASSERT_EQ(messages.size(), 40u);
  EXPECT_EQ(messages[3].channel_id, 2);
  EXPECT_EQ(messages[3].sequence, 1u);
  EXPECT_EQ(messages[3].log_time_ns, 1015u);
  EXPECT_EQ(messages[3].publish_time_ns, 1011u);
  EXPECT_EQ(messages[3].data, Payload("B-MARKER-1"));
  EXPECT_EQ(reader.ReadMessages("/a").size(), 20u);
  EXPECT_TRUE(reader.ReadMessages("/unused").empty());
}

TEST_F(McapFileTest, DataEndCarriesTheRealDataSectionCrc) {
  // DataEnd is 9 + 4 bytes, directly before the summary.
  const McapReader reader([&] {
    const fs::path path = dir_ / "small.mcap";
    WriteFileBytes(path, bytes_);
    return path.string();
  }());
  const uint64_t summary_start = reader.summary_offsets().front().group_start;
  const uint64_t data_end = summary_start - 13;
  ASSERT_EQ(bytes_[data_end], 0x0F);
  uint32_t stored;
  std::memcpy(&stored, bytes_.data() + data_end + 9, 4);
  EXPECT_EQ(stored, crc32(0, reinterpret_cast<const Bytef*>(bytes_.data()), data_end));
}

TEST_F(McapFileTest, SameCallsGiveIdenticalBytes) { EXPECT_EQ(WriteSmallFile(), bytes_); }

TEST_F(McapFileTest, CorruptedMessageGivesChunkCrcErrorWithOffset) {
  std::string bytes = bytes_;
  const size_t marker = bytes.find("B-MARKER-7");
  ASSERT_NE(marker, std::string::npos);
  bytes[marker] = 'X';
  const std::string error = ErrorFor(bytes);
  EXPECT_NE(error.find("chunk CRC"), std::string::npos) << error;
  EXPECT_NE(error.find("at byte offset "), std::string::npos) << error;
}

TEST_F(McapFileTest, CorruptedMetadataGivesDataSectionCrcError) {
  std::string bytes = bytes_;
  const size_t value = bytes.find("oval");
  ASSERT_NE(value, std::string::npos);
  bytes[value] = 'O';
  EXPECT_NE(ErrorFor(bytes).find("data section CRC"), std::string::npos);
}

TEST_F(McapFileTest, CorruptedSummaryGivesSummaryCrcError) {
  std::string bytes = bytes_;
  const size_t summary_copy = bytes.rfind("string b\n");  // the Schema copy in the summary
  ASSERT_NE(summary_copy, std::string::npos);
  bytes[summary_copy] = 'S';
  EXPECT_NE(ErrorFor(bytes).find("summary CRC"), std::string::npos);
}

TEST_F(McapFileTest, TruncatedFileNamesTheMissingMagic) {
  const std::string error = ErrorFor(bytes_.substr(0, bytes_.size() - 100));
  EXPECT_NE(error.find("trailing MCAP magic"), std::string::npos) << error;
  EXPECT_NE(error.find("at byte offset " + std::to_string(bytes_.size() - 108)), std::string::npos)
      << error;
  EXPECT_NE(ErrorFor(bytes_.substr(0, 20)).find("too short"), std::string::npos);
}

TEST_F(McapFileTest, HugeRecordLengthIsRejectedBeforeAllocating) {
  // The first record after the Header is a Chunk; give it an absurd length.
  std::string bytes = bytes_;
  uint64_t header_length;
  std::memcpy(&header_length, bytes.data() + 9, 8);
  const size_t chunk = 8 + 9 + header_length;
  ASSERT_EQ(bytes[chunk], 0x06);
  const uint64_t huge = uint64_t{1} << 60;
  std::memcpy(bytes.data() + chunk + 1, &huge, 8);
  const std::string error = ErrorFor(bytes);
  EXPECT_NE(error.find("at byte offset " + std::to_string(chunk)), std::string::npos) << error;
  EXPECT_NE(error.find("exceeds the limit"), std::string::npos) << error;
}

TEST_F(McapFileTest, BadLeadingMagicIsRejected) {
  std::string bytes = bytes_;
  bytes[1] = 'X';
  EXPECT_NE(ErrorFor(bytes).find("at byte offset 0: expected the MCAP magic"), std::string::npos);
}

TEST(McapWriterTest, RejectsInvalidUse) {
  std::ostringstream out;
  EXPECT_THROW(McapWriter(out, McapWriterOptions{}), std::runtime_error);  // no library name
  McapWriterOptions options;
  options.library = "test";
  McapWriter writer(out, options);
  EXPECT_THROW(writer.AddChannel(1, "/t", "cdr"), std::runtime_error);  // no such schema
  EXPECT_THROW(writer.Write(1, 0, 0, 0, {}), std::runtime_error);       // no such channel
  writer.Finish();
  EXPECT_THROW(writer.Finish(), std::runtime_error);
}

TEST(McapWriterTest, FailingStreamThrows) {
  std::ostringstream out;
  out.setstate(std::ios::badbit);
  McapWriterOptions options;
  options.library = "test";
  EXPECT_THROW(McapWriter(out, options), std::runtime_error);
}

}  // namespace
}  // namespace wb
