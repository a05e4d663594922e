// Compressed MCAP chunks: zstd and lz4 files read back with the same messages
// as an uncompressed one, and McapReader's errors for damaged or unknown
// compression [mcap-spec: Records, Chunk].

#include "io/internal/mcap_compression.h"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <map>

#include "io/mcap_reader.h"
#include "tests/common/per_test_directory.h"
#include "tests/io/small_mcap_file.h"

namespace wb {
namespace {

namespace fs = std::filesystem;

std::vector<McapMessage> MessagesOf(const fs::path& path) {
  std::vector<McapMessage> messages;
  McapReader(path.string()).ForEachMessage([&](const McapMessage& m) { messages.push_back(m); });
  return messages;
}

// Where the first chunk's records start in the file, and how many bytes they are:
// Chunk = prefix(9), start and end time (16), uncompressed_size (8), crc (4),
// compression (4 + n), records length (8), records.
struct ChunkRecords {
  uint64_t chunk_offset = 0, offset = 0, size = 0, uncompressed_size = 0;
  std::string compression;
};
ChunkRecords FirstChunkRecords(const fs::path& path) {
  const McapReader reader(path.string());
  const McapChunkIndex& index = reader.chunk_indexes().at(0);
  return {index.chunk_start_offset, index.chunk_start_offset + 9 + 16 + 8 + 4 + 4 + index.compression.size() + 8,
          index.compressed_size, index.uncompressed_size, index.compression};
}

class CompressionFixture : public PerTestDirectoryTest {
 protected:
  // Writes 'bytes' and returns McapReader's error for them.
  std::string ErrorFor(const std::string& bytes) {
    const fs::path path = dir_ / "damaged.mcap";
    testing::WriteFileBytes(path, bytes);
    try {
      McapReader reader(path.string());
      ADD_FAILURE() << "damaged file was accepted";
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "";
  }
  fs::path Write(const std::string& name, const std::string& bytes) {
    testing::WriteFileBytes(dir_ / name, bytes);
    return dir_ / name;
  }
};

class McapCompressionTest : public CompressionFixture, public ::testing::WithParamInterface<std::string> {};

TEST_P(McapCompressionTest, RoundTripGivesTheMessagesOfTheUncompressedFile) {
  const std::string bytes = testing::WriteSmallFile(GetParam());
  const fs::path path = Write("small.mcap", bytes);
  const McapReader reader(path.string());
  ASSERT_GT(reader.chunk_indexes().size(), 2u);
  for (const McapChunkIndex& index : reader.chunk_indexes()) {
    EXPECT_EQ(index.compression, GetParam());
    if (!GetParam().empty()) EXPECT_NE(index.compressed_size, index.uncompressed_size);
  }
  // The records start with the frame magic (zstd 0xFD2FB528, LZ4 frame 0x184D2204, little-endian), or,
  // uncompressed, with the first Schema record (opcode 0x03).
  const std::map<std::string, std::string> magic = {
      {"", "\x03"}, {"zstd", "\x28\xB5\x2F\xFD"}, {"lz4", "\x04\x22\x4D\x18"}};
  const ChunkRecords chunk = FirstChunkRecords(path);
  EXPECT_EQ(bytes.substr(chunk.offset, magic.at(GetParam()).size()), magic.at(GetParam()));

  const std::vector<McapMessage> expected = MessagesOf(Write("plain.mcap", testing::WriteSmallFile("")));
  const std::vector<McapMessage> actual = MessagesOf(path);
  ASSERT_EQ(actual.size(), expected.size());
  for (size_t i = 0; i < actual.size(); ++i) {
    EXPECT_EQ(actual[i].channel_id, expected[i].channel_id) << i;
    EXPECT_EQ(actual[i].sequence, expected[i].sequence) << i;
    EXPECT_EQ(actual[i].log_time_ns, expected[i].log_time_ns) << i;
    EXPECT_EQ(actual[i].data, expected[i].data) << i;
  }
  EXPECT_EQ(testing::WriteSmallFile(GetParam()), bytes) << "same calls must give the same bytes";
}

INSTANTIATE_TEST_SUITE_P(EveryCompression, McapCompressionTest, ::testing::Values("", "zstd", "lz4"),
                         [](const auto& info) { return info.param.empty() ? std::string("none") : info.param; });

class CompressedChunkTest : public CompressionFixture, public ::testing::WithParamInterface<std::string> {};

// A flipped byte that the decompressor accepts, changing only payload bytes:
// only the chunk CRC can notice it.
TEST_P(CompressedChunkTest, CorruptedCompressedRecordsFailTheChunkCrc) {
  const std::string bytes = testing::WriteSmallFile(GetParam());
  const ChunkRecords chunk = FirstChunkRecords(Write("small.mcap", bytes));
  const auto* compressed = reinterpret_cast<const uint8_t*>(bytes.data() + chunk.offset);
  std::vector<uint8_t> original, damaged;
  std::string why;
  ASSERT_TRUE(internal::DecompressMcapChunk(chunk.compression, compressed, chunk.size, chunk.uncompressed_size,
                                            &original, &why))
      << why;
  const std::string records(original.begin(), original.end());
  auto only_payload_changed = [&](const std::vector<uint8_t>& out) {
    for (size_t i = 0; i < out.size(); ++i) {
      if (out[i] == original[i]) continue;
      const size_t marker = records.rfind("-MARKER-", i);
      if (marker == std::string::npos || i > marker + 10 || i < marker) return false;
    }
    return out != original;
  };
  for (uint64_t at = chunk.offset; at < chunk.offset + chunk.size; ++at) {
    std::string copy = bytes;
    copy[at] = static_cast<char>(copy[at] ^ 0x01);
    const auto* data = reinterpret_cast<const uint8_t*>(copy.data() + chunk.offset);
    if (!internal::DecompressMcapChunk(chunk.compression, data, chunk.size, chunk.uncompressed_size, &damaged,
                                       &why) ||
        !only_payload_changed(damaged)) {
      continue;
    }
    const std::string error = ErrorFor(copy);
    EXPECT_NE(error.find("at byte offset " + std::to_string(chunk.offset) + ": chunk CRC 0x"), std::string::npos)
        << error;
    EXPECT_NE(error.find(" of the decompressed records does not match the stored 0x"), std::string::npos) << error;
    return;
  }
  FAIL() << "no byte of the " << GetParam() << " chunk changes only a payload when flipped";
}

TEST_P(CompressedChunkTest, UndecodableRecordsNameTheChunkAndTheSizes) {
  std::string bytes = testing::WriteSmallFile(GetParam());
  const ChunkRecords chunk = FirstChunkRecords(Write("small.mcap", bytes));
  std::memset(bytes.data() + chunk.offset, 0, 4);  // the frame's magic number
  const std::string error = ErrorFor(bytes);
  EXPECT_NE(error.find("at byte offset " + std::to_string(chunk.offset) + ": the " + std::to_string(chunk.size) +
                       " bytes of " + GetParam() + " chunk records do not decompress to the uncompressed_size of " +
                       std::to_string(chunk.uncompressed_size) + " bytes: "),
            std::string::npos)
      << error;
}

TEST_P(CompressedChunkTest, HugeUncompressedSizeIsRejectedBeforeAllocating) {
  std::string bytes = testing::WriteSmallFile(GetParam());
  const ChunkRecords chunk = FirstChunkRecords(Write("small.mcap", bytes));
  const uint64_t huge = uint64_t{1} << 60;
  std::memcpy(bytes.data() + chunk.chunk_offset + 9 + 16, &huge, 8);
  const std::string error = ErrorFor(bytes);
  EXPECT_NE(error.find("at byte offset " + std::to_string(chunk.chunk_offset) + ": chunk uncompressed_size " +
                       std::to_string(huge) + " exceeds the limit of "),
            std::string::npos)
      << error;
}

INSTANTIATE_TEST_SUITE_P(Compressed, CompressedChunkTest, ::testing::Values("zstd", "lz4"));

class UnknownCompressionTest : public CompressionFixture {};

TEST_F(UnknownCompressionTest, IsRefusedWithTheChunkAndTheKnownNames) {
  std::string bytes = testing::WriteSmallFile("zstd");
  const fs::path path = Write("small.mcap", bytes);
  const ChunkRecords chunk = FirstChunkRecords(path);
  std::memcpy(bytes.data() + chunk.offset - 8 - 4, "xz42", 4);  // same length as "zstd"
  EXPECT_EQ(ErrorFor(bytes), "McapReader: '" + (dir_ / "damaged.mcap").string() + "' at byte offset " +
                                 std::to_string(chunk.chunk_offset) +
                                 ": chunk compression 'xz42' is not supported; expected \"\" (none), "
                                 "\"zstd\" or \"lz4\"");
}

}  // namespace
}  // namespace wb
