// Replay end to end on a real simulated dataset: the harness's scores must
// agree with what the simulator measured itself, the inverse model must put
// the tips where the simulator had them, and the outputs must be readable.

#include "replay/replay_run.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>

#include "tests/replay/line_recording.h"
#include "io/trajectory.h"
#include "simulator/simulation.h"
#include "robot_model/tracks.h"

namespace wb {
namespace {

struct SimulatedDataset {
  std::string path;
  SimulationStats stats;
};

// The first 40 s of the line track: past two boxes, the wall and a reversal.
const SimulatedDataset& LineDataset() {
  static const SimulatedDataset dataset = [] {
    SimulatedDataset d;
    d.path = RecordLineTrack("replay_line.mcap", 40.0, &d.stats);
    return d;
  }();
  return dataset;
}

// The first fault each whisker's monitor declared.
std::map<int, std::string> Declared(const RunResult& run) {
  std::map<int, std::string> declared;
  for (const WhiskerHealth& w : run.sensor_faults.per_whisker) {
    if (!w.declared.empty()) declared[w.whisker] = w.declared.front().kind;
  }
  return declared;
}

std::string ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

TEST(Replay, OdometryScoresAgreeWithTheSimulatorsOwnMeasurement) {
  const SimulatedDataset& d = LineDataset();
  const std::string out = ::testing::TempDir() + "/replay_run_s2";
  ReplayOptions options;
  const ReplayResult result = RunReplay(d.path, options, out);
  ASSERT_EQ(result.run.per_loop.size(), 1u);  // 40 s is inside the first loop
  EXPECT_NEAR(result.run.per_loop.back().odometry.up_to_loop_end.rmse_m, d.stats.odom_rmse_at_loop_end_m.back(),
              1e-9);
  // The odometry estimator returns odometry: no improvement, by definition.
  EXPECT_DOUBLE_EQ(result.run.per_loop.back().difference_pct, 0.0);
  EXPECT_EQ(ReadTum(out + "/estimate.tum").size(), ReadTum(out + "/groundtruth.tum").size());
}

TEST(Replay, InverseModelPutsContactTipsWithinTwoMillimetresOfTheTruth) {
  const ReplayResult result = RunReplay(LineDataset().path, ReplayOptions{}, ::testing::TempDir() + "/replay_tips");
  ASSERT_GT(result.run.tip_error.count, 100u);
  EXPECT_LT(result.run.tip_error.median_m, 0.002);
}

TEST(Replay, MapIsABinaryPcdThatHoldsEveryPoint) {
  const std::string out = ::testing::TempDir() + "/replay_map";
  const ReplayResult result = RunReplay(LineDataset().path, ReplayOptions{}, out);
  ASSERT_GT(result.run.map_points, 10u);
  const std::string pcd = ReadAll(out + "/map.pcd");
  const std::string points_line = "POINTS " + std::to_string(result.run.map_points) + "\nDATA binary\n";
  const size_t data_start = pcd.find(points_line);
  ASSERT_NE(data_start, std::string::npos);
  EXPECT_EQ(pcd.size(), data_start + points_line.size() + 12 * result.run.map_points);
}

TEST(Replay, FewerWhiskersSeeFewerContacts) {
  const ReplayResult s2 = RunReplay(LineDataset().path, ReplayOptions{}, ::testing::TempDir() + "/replay_s2");
  ReplayOptions n6;
  n6.configuration = "N6";  // 8 whiskers
  const ReplayResult few = RunReplay(LineDataset().path, n6, ::testing::TempDir() + "/replay_n6");
  EXPECT_LT(few.run.tip_error.count, s2.run.tip_error.count);
  EXPECT_EQ(few.run.enabled_whiskers, 8);
}

TEST(Replay, SplitsARandomTrackIntoTheLoopsTheSimulationDrove) {
  // The random track's layout has its own seed, not the dataset's noise seed:
  // the replay must rebuild the very track the simulation drove, or its loop
  // ends (and every per-loop error) fall elsewhere.
  SimulationOptions options;
  options.seed = 3;
  options.track.name = "random";
  options.track.loops = 2;
  options.track.seed = 2;
  options.max_duration_s = MakeTrack(options.track).loop_start_s()[1] + 10.0;  // into the second element
  const std::string path = ::testing::TempDir() + "/replay_random.mcap";
  DatasetWriter writer(path, MakeDatasetInfo(options, "whiskerbench test"));
  const SimulationStats stats = Simulate(options, [&](const SimFrame& frame) { writer.Write(frame); });
  writer.Close();
  const ReplayResult result = RunReplay(path, ReplayOptions{}, ::testing::TempDir() + "/replay_random");
  ASSERT_EQ(result.run.per_loop.size(), 2u);
  ASSERT_EQ(stats.odom_rmse_at_loop_end_m.size(), 2u);
  for (size_t k = 0; k < 2; ++k) {
    EXPECT_NEAR(result.run.per_loop[k].odometry.up_to_loop_end.rmse_m, stats.odom_rmse_at_loop_end_m[k], 1e-9) << k;
  }
}

TEST(Replay, UnknownConfigurationAndEstimatorAreRejected) {
  ReplayOptions options;
  options.configuration = "N9";
  EXPECT_THROW(RunReplay(LineDataset().path, options, ::testing::TempDir() + "/replay_bad"), std::invalid_argument);
  options.configuration = "S2";
  options.estimator = "magic";
  EXPECT_THROW(RunReplay(LineDataset().path, options, ::testing::TempDir() + "/replay_bad"), std::invalid_argument);
}

TEST(Replay, AHealthyDatasetHasNoSensorDeclaredFaulty) {
  const ReplayResult result = RunReplay(LineDataset().path, ReplayOptions{}, ::testing::TempDir() + "/replay_healthy");
  EXPECT_TRUE(Declared(result.run).empty()) << ToJson(result.run)["sensor_faults"].dump();
}

TEST(Replay, InjectedSensorFaultsAreDeclaredForTheirWhiskersOnlyAndExcluded) {
  ReplayOptions options;  // S2: arrays 0, 2, 3, 5 and both side arrays
  options.faults = ParseSensorFaultPlan("frozen:0@5,zero:1@5,saturated:2@5,array:5@10,dropped:0.05", 9);
  options.faults.faults.push_back({SensorFaultKind::kDrift, 3, 5.0, 0.02});
  const ReplayResult result = RunReplay(LineDataset().path, options, ::testing::TempDir() + "/replay_faults");
  std::map<int, std::string> expected = {{0, "frozen"}, {1, "zero"}, {2, "saturated"}, {3, "implausible"}};
  for (int w = 40; w < 48; ++w) expected[w] = "zero";
  EXPECT_EQ(Declared(result.run), expected) << ToJson(result.run)["sensor_faults"].dump();
  // Excluded from the moment they were declared to the end: 35 s or 30 s at
  // 100 Hz, less the dropped frames (never read).
  std::map<int, int64_t> excluded;
  for (const WhiskerHealth& w : result.run.sensor_faults.per_whisker) excluded[w.whisker] = w.excluded_readings;
  EXPECT_GT(excluded.at(1), 3200);
  EXPECT_GT(excluded.at(45), 2700);
  EXPECT_NEAR(static_cast<double>(result.run.sensor_faults.dropped_frames), 0.05 * 4000, 60);
}

TEST(Replay, GivesTheEstimatorTheNormalisedReadingsOfTheEnabledWhiskersAndRecordsItsStatistics) {
  // The circle into its second loop: the first boxes come round again, a loop candidate.
  const std::string path = ::testing::TempDir() + "/replay_circle_110s.mcap";
  SimulationOptions simulation;
  simulation.track.name = "circle";
  simulation.track.loops = 2;
  simulation.max_duration_s = 110.0;
  DatasetWriter writer(path, MakeDatasetInfo(simulation, "whiskerbench test"));
  Simulate(simulation, [&](const SimFrame& frame) { writer.Write(frame); });
  writer.Close();

  const std::string out = ::testing::TempDir() + "/replay_gate";
  ReplayOptions options;
  options.estimator = "core";
  // A threshold every score meets: the gate sees readings (without them every
  // candidate scores +infinity and is rejected by recognition).
  options.estimator_parameters = {{"place_threshold", 1.0}};
  const ReplayResult gated = RunReplay(path, options, out);
  const LoopClosureScores& closures = gated.run.loop_closures;
  ASSERT_GT(closures.accepted + closures.rejected, 0) << "no loop candidate to gate";
  const nlohmann::json& statistics = gated.run.estimator_statistics;
  ASSERT_TRUE(statistics.contains("loop_candidates_rejected_by_place_recognition"));
  EXPECT_EQ(statistics["loop_candidates_rejected_by_place_recognition"].get<int>(), 0);
  EXPECT_EQ(gated.run.estimator_parameters["place_threshold"].get<double>(), 1.0);
}

// Two full loops of the circle: the second meets the first loop's boxes, and
// the core closes loops there.
TEST(Replay, ListsEveryAcceptedLoopClosureWithItsErrorAgainstTheTruth) {
  const std::string path = ::testing::TempDir() + "/replay_circle_2loops.mcap";
  SimulationOptions simulation;
  simulation.track.name = "circle";
  simulation.track.loops = 2;
  DatasetWriter writer(path, MakeDatasetInfo(simulation, "whiskerbench test"));
  Simulate(simulation, [&](const SimFrame& frame) { writer.Write(frame); });
  writer.Close();

  ReplayOptions options;
  options.estimator = "core";
  const ReplayResult result = RunReplay(path, options, ::testing::TempDir() + "/replay_closures");
  const LoopClosureScores& closures = result.run.loop_closures;
  ASSERT_GT(closures.accepted, 0) << "no loop closed in two loops";
  ASSERT_EQ(closures.each.size(), static_cast<size_t>(closures.accepted));
  int beyond = 0;
  for (const LoopClosureScore& c : closures.each) {
    // From the earlier pass to the later one, a loop of the track apart at least.
    EXPECT_GT(c.to_s - c.from_s, 20.0);
    EXPECT_GE(c.error_m, 0.0);
    // The core's closures are within centimetres and about a degree of the
    // truth (measured: at most 2.5 cm and 1.07 deg), well inside the 0.2 m /
    // 5 deg that make one false.
    EXPECT_LT(c.error_m, 0.05);
    EXPECT_LT(c.error_deg, 1.5);
    const bool is_false = c.error_m > 0.2 || c.error_deg > 5.0;
    EXPECT_EQ(c.is_false, is_false);
    beyond += is_false;
  }
  EXPECT_EQ(closures.false_accepted, beyond);
}

}  // namespace
}  // namespace wb
