// The rules of McapReaderOptions and McapWriterOptions, each with its text,
// and the entry points that refuse invalid options.

#include <gtest/gtest.h>

#include <sstream>
#include <stdexcept>
#include <string>

#include "io/mcap_reader.h"
#include "io/mcap_writer.h"

namespace wb {
namespace {

TEST(McapReaderOptions, DefaultsAreValid) {
  std::string why;
  EXPECT_TRUE(McapReaderOptions{}.IsValid(&why)) << why;
}

TEST(McapReaderOptions, MaxRecordBytesMustBePositive) {
  McapReaderOptions options;
  options.max_record_bytes = 0;
  std::string why;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_EQ(why, "max_record_bytes must be positive, got 0");
}

TEST(McapReaderOptions, TheReaderRefusesInvalidOptionsBeforeOpeningTheFile) {
  McapReaderOptions options;
  options.max_record_bytes = 0;
  try {
    McapReader("/nonexistent/never.mcap", options);
    FAIL() << "invalid options were accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "McapReader: max_record_bytes must be positive, got 0");
  }
}

McapWriterOptions ValidWriterOptions() {
  McapWriterOptions options;
  options.library = "mcap_options_test";
  return options;
}

TEST(McapWriterOptions, ValidWithALibraryName) {
  std::string why;
  EXPECT_TRUE(ValidWriterOptions().IsValid(&why)) << why;
}

TEST(McapWriterOptions, LibraryMustNameTheWriter) {
  McapWriterOptions options = ValidWriterOptions();
  options.library = "";
  std::string why;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_EQ(why,
            "library must name the writing program and its version, e.g. \"whiskerbench 0.1.0\", "
            "got \"\"");
}

TEST(McapWriterOptions, ChunkSizeMustBePositive) {
  McapWriterOptions options = ValidWriterOptions();
  options.chunk_size_bytes = 0;
  std::string why;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_EQ(why, "chunk_size_bytes must be positive, got 0");
}

TEST(McapWriterOptions, CompressionIsZstdByDefault) { EXPECT_EQ(McapWriterOptions().compression, "zstd"); }

TEST(McapWriterOptions, CompressionMustBeAnMcapName) {
  McapWriterOptions options = ValidWriterOptions();
  std::string why;
  for (const char* known : {"", "zstd", "lz4"}) {
    options.compression = known;
    EXPECT_TRUE(options.IsValid(&why)) << known << ": " << why;
  }
  options.compression = "gzip";
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_EQ(why, "compression must be \"zstd\", \"lz4\" or \"\" (none), got \"gzip\"");
}

TEST(McapWriterOptions, TheWriterRefusesInvalidOptionsBeforeWriting) {
  McapWriterOptions options = ValidWriterOptions();
  options.chunk_size_bytes = 0;
  std::ostringstream out;
  try {
    McapWriter writer(out, options);
    FAIL() << "invalid options were accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "McapWriter: chunk_size_bytes must be positive, got 0");
  }
  EXPECT_TRUE(out.str().empty());
}

}  // namespace
}  // namespace wb
