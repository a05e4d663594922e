#include "common/file_util.h"

#include <gtest/gtest.h>

#include <string>

#include "tests/common/per_test_directory.h"

namespace wb {
namespace {

// FIPS 180-2 appendices B.1 and B.3, and the digest of no bytes at all.
constexpr const char* kSha256OfAbc = "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad";
constexpr const char* kSha256OfMillionA = "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0";
constexpr const char* kSha256OfNothing = "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855";

class Sha256Test : public PerTestDirectoryTest {};

TEST_F(Sha256Test, OfAStringAndOfAFileMatchTheStandardsTestVectors) {
  EXPECT_EQ(Sha256OfString("abc"), kSha256OfAbc);
  EXPECT_EQ(Sha256OfString(""), kSha256OfNothing);
  WriteFileAtomically((dir_ / "abc.txt").string(), "abc");
  EXPECT_EQ(Sha256OfFile((dir_ / "abc.txt").string()), kSha256OfAbc);
}

TEST_F(Sha256Test, OfAMillionBytesReadInSeveralBuffersMatchesTheStandardsTestVector) {
  const std::string bytes(1000000, 'a');  // 15 reads of 64 KiB and a partial one
  EXPECT_EQ(Sha256OfString(bytes), kSha256OfMillionA);
  WriteFileAtomically((dir_ / "a.bin").string(), bytes);
  EXPECT_EQ(Sha256OfFile((dir_ / "a.bin").string()), kSha256OfMillionA);
}

}  // namespace
}  // namespace wb
