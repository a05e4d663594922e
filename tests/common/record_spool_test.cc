#include "common/record_spool.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <string>
#include <stdexcept>
#include <vector>

namespace wb {
namespace {

std::vector<int64_t> ReadAll(const RecordSpool<int64_t>& spool) {
  std::vector<int64_t> records;
  RecordSpool<int64_t>::Reader reader = spool.Read();
  for (int64_t r; reader.Next(&r);) records.push_back(r);
  return records;
}

TEST(RecordSpool, GivesBackEveryRecordInOrderAsOftenAsItIsRead) {
  RecordSpool<int64_t> spool("test records");
  std::vector<int64_t> expected;
  // Across several blocks, the last one partly filled.
  for (int64_t i = 0; i < static_cast<int64_t>(2 * RecordSpool<int64_t>::kBlockRecords + 5); ++i) {
    spool.Append(i * i - 7);
    expected.push_back(i * i - 7);
  }
  EXPECT_EQ(spool.size(), expected.size());
  EXPECT_EQ(ReadAll(spool), expected);
  EXPECT_EQ(ReadAll(spool), expected);
  // Appending goes on after a read, and a reader made before sees it too.
  RecordSpool<int64_t>::Reader early = spool.Read();
  spool.Append(42);
  expected.push_back(42);
  std::vector<int64_t> records;
  for (int64_t r; early.Next(&r);) records.push_back(r);
  EXPECT_EQ(records, expected);
}

TEST(RecordSpool, ReadsAnyRangeBackIncludingRecordsNotYetWritten) {
  RecordSpool<int64_t> spool("test records");
  const int64_t count = static_cast<int64_t>(RecordSpool<int64_t>::kBlockRecords + 10);
  for (int64_t i = 0; i < count; ++i) spool.Append(3 * i);
  std::vector<int64_t> range;
  spool.ReadRange(RecordSpool<int64_t>::kBlockRecords - 2, 5, &range);  // across the block still in memory
  EXPECT_EQ(range, (std::vector<int64_t>{3 * (count - 12), 3 * (count - 11), 3 * (count - 10), 3 * (count - 9),
                                          3 * (count - 8)}));
  spool.ReadRange(7, 0, &range);
  EXPECT_TRUE(range.empty());
  EXPECT_THROW(spool.ReadRange(static_cast<size_t>(count) - 1, 2, &range), std::runtime_error);
}

TEST(RecordSpool, SaysWhichFolderItCannotWriteTo) {
  const char* previous = std::getenv("TMPDIR");
  const std::string saved = previous != nullptr ? previous : "";
  setenv("TMPDIR", "/nonexistent-whiskerbench-dir", 1);
  try {
    RecordSpool<int64_t> spool("test records");
    ADD_FAILURE() << "made a spool in a folder that does not exist";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("test records"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("/nonexistent-whiskerbench-dir"), std::string::npos) << e.what();
  }
  if (previous != nullptr) {
    setenv("TMPDIR", saved.c_str(), 1);
  } else {
    unsetenv("TMPDIR");
  }
}

TEST(RecordSpool, KeepsAPoseExactly) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.rotate(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()));
  T.translation() << 1.0 / 3.0, -2.5e-7, 12345.678;
  RecordSpool<PoseRecord> spool("test poses");
  spool.Append(ToPoseRecord(T));
  PoseRecord back;
  ASSERT_TRUE(spool.Read().Next(&back));
  EXPECT_TRUE(FromPoseRecord(back).matrix() == T.matrix());
}

}  // namespace
}  // namespace wb
