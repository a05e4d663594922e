// Place recognition calibration on simulated spins (study/place_calibration.h):
// what the calibration concludes, and that its outputs are complete.

#include "study/place_calibration.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "simulator/simulation_dataset.h"
#include "common/file_util.h"
#include "simulator/calibration_places.h"

namespace wb {
namespace {

std::string SimulateSpin(const std::string& place) {
  const std::string path = ::testing::TempDir() + "/spin_" + place + ".mcap";
  const SimulationOptions options = CalibrationSpinOptions(FindCalibrationPlace(place), 1);
  DatasetWriter writer(path, MakeDatasetInfo(options, "whiskerbench test"));
  Simulate(options, [&](const SimFrame& frame) { writer.Write(frame); });
  writer.Close();
  return path;
}

TEST(PlaceCalibration, OnBareFloorTheWhiskersFeelNothingAndTheCalibrationIsFlaggedWithItsReason) {
  const std::string out = ::testing::TempDir() + "/calibration_F2";
  std::filesystem::remove_all(out);
  const PlaceCalibrationResult r = CalibratePlace(SimulateSpin("F2"), PlaceCalibrationOptions{}, out);
  // Every template is noise against noise: no turn's end stands out.
  EXPECT_TRUE(r.calibration.failed);
  EXPECT_EQ(r.calibration.first_turn_end, -1);
  EXPECT_EQ(r.calibration.reason.rfind("no end of the first turn", 0), 0u) << r.calibration.reason;
  EXPECT_TRUE(r.json["failed"].get<bool>());
  EXPECT_TRUE(r.json["s_thresh"].is_null());

  // One template per frame from the end of the warm-up turn (the 2 s
  // standstill, a 1 s ramp to 0.3 rad/s, then 2 pi: 23.44 s); the true turn
  // (ground truth, for the report) reaches the spin's two full turns.
  EXPECT_NEAR(r.turn_start_s, 2.0 + 0.5 + 2.0 * M_PI / 0.3, 2e-3);
  ASSERT_EQ(r.template_time_s.size(), r.calibration.min_score.size());
  EXPECT_NEAR(r.template_time_s.front(), r.turn_start_s, 0.01);
  EXPECT_NEAR(r.true_turn_deg.back(), 720.0, 10.0);
  EXPECT_NEAR(r.template_time_s.back(), r.template_time_s.front() + 4.0 * M_PI / 0.3 + 0.5, 0.02);  // to the stop

  std::ifstream csv(out + "/scores.csv");
  std::string line;
  size_t rows = 0;
  std::getline(csv, line);
  EXPECT_EQ(line, "template,time_s,true_turn_deg,min_score,detection_score,filtered_score,region");
  while (std::getline(csv, line)) ++rows;
  EXPECT_EQ(rows, r.template_time_s.size());
  EXPECT_TRUE(std::filesystem::exists(out + "/scores.png"));
  EXPECT_EQ(nlohmann::json::parse(ReadFileToString(out + "/calibration.json")), r.json);
}

// The paper's calibration where it should work: beside a box edge, after the
// warm-up turn, the scores alone find both turn ends within 10 deg of the
// true full turns, and the familiar turn repeats the novel one well enough
// for a confident threshold. (Without the warm-up the first turn reads what
// the start left the masts riding the box top, and its end was found at 633
// deg; with Bullet's per-axis hinge springs those masts wander between four
// directions and the second end was not found; docs/place_recognition.md.)
TEST(PlaceCalibration, BesideABoxEdgeBothTurnEndsAreFoundWithinTenDegreesAndTheThresholdIsConfident) {
  const PlaceCalibrationResult r =
      CalibratePlace(SimulateSpin("B1"), PlaceCalibrationOptions{}, ::testing::TempDir() + "/calibration_B1");
  const SpinCalibration& c = r.calibration;
  EXPECT_FALSE(c.failed) << c.reason;
  ASSERT_GE(c.first_turn_end, 0);
  ASSERT_GE(c.second_turn_end, 0);
  EXPECT_NEAR(r.true_turn_deg[static_cast<size_t>(c.first_turn_end)], 360.0, 10.0);
  EXPECT_NEAR(r.true_turn_deg[static_cast<size_t>(c.second_turn_end)], 720.0, 10.0);
  EXPECT_GE(c.threshold.confidence, 1.0);
  EXPECT_GT(c.threshold.s_thresh, 0.0);
}

// The paper's people walking past: a box slides in under the robot during the
// familiar turn, its templates become novel, and the confidence says so.
TEST(PlaceCalibration, ABoxSlidInDuringTheFamiliarTurnSpoilsTheCalibration) {
  const PlaceCalibrationResult r =
      CalibratePlace(SimulateSpin("S1"), PlaceCalibrationOptions{}, ::testing::TempDir() + "/calibration_S1");
  EXPECT_TRUE(r.calibration.failed);
  EXPECT_LT(r.calibration.threshold.confidence, 1.0) << r.calibration.reason;
}

TEST(PlaceCalibration, ARecordingThatEndsBeforeTheTurningStartsIsAClearError) {
  const std::string path = ::testing::TempDir() + "/spin_short.mcap";
  SimulationOptions options = CalibrationSpinOptions(FindCalibrationPlace("F1"), 1);
  options.max_duration_s = 1.0;  // inside the 2 s standstill
  DatasetWriter writer(path, MakeDatasetInfo(options, "whiskerbench test"));
  Simulate(options, [&](const SimFrame& frame) { writer.Write(frame); });
  writer.Close();
  try {
    CalibratePlace(path, PlaceCalibrationOptions{}, "");
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("ends before the turning starts"), std::string::npos) << e.what();
  }
}

TEST(PlaceCalibrationOptions, TheTemplatesHaveAConfigurationOfWhiskers) {
  PlaceCalibrationOptions options;
  std::string why;
  EXPECT_TRUE(options.IsValid(&why)) << why;
  options.configuration = "";
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_EQ(why, "configuration must name the whiskers of the templates, got an empty name");
}

TEST(PlaceCalibration, OptionsThatAreNotValidFailBeforeTheDatasetIsOpened) {
  PlaceCalibrationOptions options;
  options.configuration = "";
  try {
    CalibratePlace("/nonexistent/spin.mcap", options, "");
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "place calibration: configuration must name the whiskers of the templates, got an empty name");
  }
}

}  // namespace
}  // namespace wb
