// Place recognition calibration on simulated spins (replay/place_calibration.h):
// what the calibration concludes, and that its outputs are complete.

#include "replay/place_calibration.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "apps/simulation_dataset.h"
#include "replay/file_util.h"
#include "robot_model/calibration_places.h"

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

  // One template per frame from the end of the standstill; the true turn
  // (ground truth, for the report) reaches the spin's two full turns.
  EXPECT_DOUBLE_EQ(r.turn_start_s, 2.0);
  ASSERT_EQ(r.template_time_s.size(), r.calibration.min_score.size());
  EXPECT_NEAR(r.template_time_s.front(), 2.0, 1e-9);
  EXPECT_NEAR(r.true_turn_deg.back(), 720.0, 10.0);
  EXPECT_NEAR(r.template_time_s.back(), r.template_time_s.front() + 42.9, 0.1);  // 4 pi at 0.3 rad/s, 1 s ramps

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

}  // namespace
}  // namespace wb
