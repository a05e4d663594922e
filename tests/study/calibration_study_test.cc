// The calibration study's recordings and the rules of its options
// (study/calibration_study.h).

#include "study/calibration_study.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "tests/common/broken_rule.h"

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

TEST(CalibrationStudyOptions, TheDefaultsAreValid) {
  std::string why;
  EXPECT_TRUE(CalibrationStudyOptions{}.IsValid(&why)) << why;
}

INSTANTIATE_TEST_SUITE_P(
    CalibrationStudyOptions, RuleTest,
    testing::Values(
        Broken<CalibrationStudyOptions>("AHandPickedThresholdIsPositive",
                                        [](CalibrationStudyOptions* o) { o->manual_thresholds = {0.001, 0.0}; },
                                        "manual_thresholds must be positive and finite, got 0"),
        Broken<CalibrationStudyOptions>("AHandPickedThresholdIsFinite",
                                        [](CalibrationStudyOptions* o) { o->manual_thresholds = {std::nan("")}; },
                                        "manual_thresholds must be positive and finite, got nan"),
        Broken<CalibrationStudyOptions>("LoopsAreOneToTwenty", [](CalibrationStudyOptions* o) { o->loops = 0; },
                                        "loops must be 1..20, got 0"),
        Broken<CalibrationStudyOptions>("AtLeastOneJobRuns", [](CalibrationStudyOptions* o) { o->jobs = -2; },
                                        "jobs must be at least 1, got -2"),
        Broken<CalibrationStudyOptions>("TheOutputFolderHasAName",
                                        [](CalibrationStudyOptions* o) { o->output_dir = ""; },
                                        "output_dir must name a folder, got an empty name"),
        Broken<CalibrationStudyOptions>("NoPlaceIsListedTwice",
                                        [](CalibrationStudyOptions* o) { o->places = {"B1", "F2", "B1"}; },
                                        "places list 'B1' twice"),
        Broken<CalibrationStudyOptions>("NoTrackIsListedTwice",
                                        [](CalibrationStudyOptions* o) { o->tracks = {"eight", "eight"}; },
                                        "tracks list 'eight' twice")),
    RuleName);

TEST(CalibrationStudyOptions, OptionsThatAreNotValidFailBeforeAnyRecordingIsListed) {
  CalibrationStudyOptions options;
  options.loops = 0;
  EXPECT_EQ(InvalidArgumentOf([&] { CalibrationStudyDatasets(options); }),
            "calibration study: loops must be 1..20, got 0");
  EXPECT_THROW(RunCalibrationStudy(options, {}), std::invalid_argument);
}

}  // namespace
}  // namespace wb
