// A robot's bag through the replay: a whiskerbench dataset read as an RM3 bag (its /whiskers
// WhiskerArrays, /odom, /imu and /ground_truth/odom only) must give the replay of the dataset
// itself, since at 20 Hz every frame has its array and the Spherical values undo to the same
// readings; without ground truth the run is written but not scored.

#include "replay/replay_run.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include <nlohmann/json.hpp>

#include "simulator/simulation.h"
#include "simulator/simulation_dataset.h"

namespace wb {
namespace {

// The first 30 s of the line track (seed 7) at the RM3 driver's 20 Hz: past the first box.
std::string RecordLineAt20Hz(const std::string& name, Rm3Representation representation) {
  const std::string path = ::testing::TempDir() + "/" + name;
  SimulationOptions options;
  options.track.name = "line";
  options.max_duration_s = 30.0;
  options.sensor_rate_hz = 20.0;
  options.rm3_representation = representation;
  DatasetWriter writer(path, MakeDatasetInfo(options, "whiskerbench test"));
  Simulate(options, [&](const SimFrame& frame) { writer.Write(frame); });
  writer.Close();
  return path;
}

const std::string& LineAt20Hz() {
  static const std::string path = RecordLineAt20Hz("rm3_bag_line_20hz.mcap", Rm3Representation::kSpherical);
  return path;
}

Rm3BagReplayOptions DatasetAsBag(const std::string& dataset = LineAt20Hz()) {
  Rm3BagReplayOptions bag;
  bag.topics = {"/whiskers", "/odom", "/imu", "/ground_truth/odom"};
  bag.units_from = dataset;
  return bag;
}

ReplayOptions Core() {
  ReplayOptions options;
  options.estimator = "core";
  return options;
}

TEST(Rm3BagReplay, ADatasetReadAsAnRm3BagGivesTheDatasetsOwnOdometryAndEstimate) {
  const ReplayResult dataset = RunReplay(LineAt20Hz(), Core(), ::testing::TempDir() + "/rm3_bag_dataset_run");
  const ReplayResult bag = RunBagReplay(LineAt20Hz(), DatasetAsBag(), Core(), ::testing::TempDir() + "/rm3_bag_run");
  ASSERT_TRUE(bag.run.scored);
  ASSERT_TRUE(bag.run.bag.has_value());
  EXPECT_EQ(bag.run.frames, dataset.run.frames);
  EXPECT_EQ(bag.run.bag->whisker_messages, dataset.run.frames);
  EXPECT_EQ(bag.run.bag->scans_outside_coverage, 0);
  EXPECT_EQ(bag.run.bag->representation, "Spherical");
  const ThesisErrors& odometry = bag.run.per_loop.back().odometry.up_to_loop_end;
  EXPECT_NEAR(odometry.rmse_m, dataset.run.per_loop.back().odometry.up_to_loop_end.rmse_m, 1e-12);
  EXPECT_NEAR(bag.run.per_loop.back().estimate.up_to_loop_end.rmse_m,
              dataset.run.per_loop.back().estimate.up_to_loop_end.rmse_m, 1e-9);
  EXPECT_EQ(bag.run.map_points, dataset.run.map_points);
  EXPECT_EQ(bag.run.loop_closures.accepted, dataset.run.loop_closures.accepted);
}

TEST(Rm3BagReplay, TheCartesianRepresentationGivesTheDatasetsOwnEstimateToo) {
  const std::string cartesian = RecordLineAt20Hz("rm3_bag_line_20hz_cartesian.mcap", Rm3Representation::kCartesian);
  const ReplayResult dataset = RunReplay(cartesian, Core(), ::testing::TempDir() + "/rm3_bag_cartesian_dataset_run");
  const ReplayResult bag =
      RunBagReplay(cartesian, DatasetAsBag(cartesian), Core(), ::testing::TempDir() + "/rm3_bag_cartesian_run");
  EXPECT_EQ(bag.run.bag->representation, "Cartesian");
  EXPECT_NEAR(bag.run.per_loop.back().estimate.up_to_loop_end.rmse_m,
              dataset.run.per_loop.back().estimate.up_to_loop_end.rmse_m, 1e-9);
  EXPECT_EQ(bag.run.map_points, dataset.run.map_points);
}

TEST(Rm3BagReplay, ABagWithoutGroundTruthIsReplayedAndWrittenButNotScored) {
  Rm3BagReplayOptions bag = DatasetAsBag();
  bag.topics.truth = "";
  const std::string out = ::testing::TempDir() + "/rm3_bag_no_truth";
  const ReplayResult result = RunBagReplay(LineAt20Hz(), bag, Core(), out);
  EXPECT_FALSE(result.run.scored);
  EXPECT_GT(result.run.map_points, 0u);
  EXPECT_FALSE(std::filesystem::exists(out + "/groundtruth.tum"));
  EXPECT_TRUE(std::filesystem::exists(out + "/estimate.tum"));
  std::ifstream in(out + "/result.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_FALSE(j.contains("per_loop"));
  EXPECT_FALSE(j.contains("ape"));
  EXPECT_TRUE(j["rm3_bag"]["topics"]["truth"].is_null());
}

TEST(Rm3BagReplay, TheNominalUnitsStandInForAnUncalibratedRobotAndAreSaidToBe) {
  Rm3BagReplayOptions bag = DatasetAsBag();
  bag.units_from = "";
  const ReplayResult result = RunBagReplay(LineAt20Hz(), bag, ReplayOptions{}, ::testing::TempDir() + "/rm3_bag_nominal");
  EXPECT_EQ(result.run.bag->units, "nominal");
  EXPECT_EQ(result.run.dataset.seed, 0u);
  EXPECT_EQ(result.run.dataset.track, "rm3 bag");
  EXPECT_GT(result.run.map_points, 0u);
}

TEST(Rm3BagReplay, LoopEndsOutsideTheRunAreLeftOutAndTheLastLoopEndsWithTheData) {
  Rm3BagReplayOptions bag = DatasetAsBag();
  bag.loop_ends_s = {10.0, 99.0};
  const ReplayResult result =
      RunBagReplay(LineAt20Hz(), bag, ReplayOptions{}, ::testing::TempDir() + "/rm3_bag_loops");
  ASSERT_EQ(result.run.per_loop.size(), 2u);
  EXPECT_DOUBLE_EQ(result.run.per_loop[0].odometry.end_stamp_s, 10.0);
}

TEST(Rm3BagReplay, LoopEndsThatDoNotIncreaseAreRefusedBeforeTheBagIsRead) {
  Rm3BagReplayOptions bag = DatasetAsBag();
  bag.loop_ends_s = {10.0, 5.0};
  try {
    RunBagReplay(LineAt20Hz(), bag, ReplayOptions{}, ::testing::TempDir() + "/rm3_bag_bad_loops");
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "replay of a bag: loop ends must be finite and increasing, got 5 as end 2");
  }
}

}  // namespace
}  // namespace wb
