// The rules of the recordings cache's options (study/dataset_cache.h).

#include "study/dataset_cache.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace wb {
namespace {

TEST(StudyDatasetCacheOptions, AFolderAndOneJobAreValid) {
  DatasetCacheOptions options;
  options.dir = "datasets";
  std::string why;
  EXPECT_TRUE(options.IsValid(&why)) << why;
}

TEST(StudyDatasetCacheOptions, TheRecordingsHaveAFolder) {
  std::string why;
  EXPECT_FALSE(DatasetCacheOptions{}.IsValid(&why));
  EXPECT_EQ(why, "dir must name the folder of the recordings, got an empty name");
}

TEST(StudyDatasetCacheOptions, AtLeastOneSimulationRuns) {
  DatasetCacheOptions options;
  options.dir = "datasets";
  options.jobs = 0;
  std::string why;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_EQ(why, "jobs must be at least 1, got 0");
}

TEST(StudyDatasetCacheOptions, EnsuringDatasetsWithOptionsThatAreNotValidThrowsWithTheRule) {
  try {
    EnsureDatasets({}, DatasetCacheOptions{});
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "dataset cache: dir must name the folder of the recordings, got an empty name");
  }
}

}  // namespace
}  // namespace wb
