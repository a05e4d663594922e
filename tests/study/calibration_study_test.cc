// The calibration study's recordings (study/calibration_study.h).

#include "study/calibration_study.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace wb {
namespace {

TEST(CalibrationStudyTest, RecordsOneSpinPerPlaceAndEachTrackOnceAndRejectsAnUnknownPlace) {
  CalibrationStudyOptions options;
  const std::vector<DatasetKey> keys = CalibrationStudyDatasets(options);
  ASSERT_EQ(keys.size(), 8u + 2u);
  EXPECT_EQ(DatasetFileName(keys.front()), "spin_B1_seed1.mcap");
  // The tracks are the other studies' recordings of them.
  EXPECT_EQ(DatasetFileName(keys.back()), "random_3loops_seed1.mcap");
  options.places = {"B1", "X9"};
  EXPECT_THROW(CalibrationStudyDatasets(options), std::invalid_argument);
}

}  // namespace
}  // namespace wb
