// The calibration study's recordings and the rules of its options
// (study/calibration_study.h).

#include "study/calibration_study.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace wb {
namespace {

std::string WhyNotValid(const CalibrationStudyOptions& options) {
  std::string why;
  EXPECT_FALSE(options.IsValid(&why));
  return why;
}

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

TEST(CalibrationStudyOptions, TheDefaultsAreValid) {
  std::string why;
  EXPECT_TRUE(CalibrationStudyOptions{}.IsValid(&why)) << why;
}

TEST(CalibrationStudyOptions, AHandPickedThresholdIsPositiveAndFinite) {
  CalibrationStudyOptions options;
  options.manual_thresholds = {0.001, 0.0};
  EXPECT_EQ(WhyNotValid(options), "manual_thresholds must be positive and finite, got 0");
  options.manual_thresholds = {std::nan("")};
  EXPECT_EQ(WhyNotValid(options), "manual_thresholds must be positive and finite, got nan");
}

TEST(CalibrationStudyOptions, LoopsAreOneToTwenty) {
  CalibrationStudyOptions options;
  options.loops = 0;
  EXPECT_EQ(WhyNotValid(options), "loops must be 1..20, got 0");
}

TEST(CalibrationStudyOptions, AtLeastOneJobRuns) {
  CalibrationStudyOptions options;
  options.jobs = -2;
  EXPECT_EQ(WhyNotValid(options), "jobs must be at least 1, got -2");
}

TEST(CalibrationStudyOptions, TheOutputFolderHasAName) {
  CalibrationStudyOptions options;
  options.output_dir = "";
  EXPECT_EQ(WhyNotValid(options), "output_dir must name a folder, got an empty name");
}

TEST(CalibrationStudyOptions, NoPlaceIsListedTwice) {
  CalibrationStudyOptions options;
  options.places = {"B1", "F2", "B1"};
  EXPECT_EQ(WhyNotValid(options), "places list 'B1' twice");
}

TEST(CalibrationStudyOptions, NoTrackIsListedTwice) {
  CalibrationStudyOptions options;
  options.tracks = {"eight", "eight"};
  EXPECT_EQ(WhyNotValid(options), "tracks list 'eight' twice");
}

TEST(CalibrationStudyOptions, OptionsThatAreNotValidFailBeforeAnyRecordingIsListed) {
  CalibrationStudyOptions options;
  options.loops = 0;
  try {
    CalibrationStudyDatasets(options);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "calibration study: loops must be 1..20, got 0");
  }
  EXPECT_THROW(RunCalibrationStudy(options, {}), std::invalid_argument);
}

}  // namespace
}  // namespace wb
