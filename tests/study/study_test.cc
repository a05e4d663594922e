#include "study/study.h"

#include <gtest/gtest.h>

#include <fstream>

#include "study/calibration_study.h"
#include "robot_model/whisker_configurations.h"

#include "tests/common/per_test_directory.h"

namespace wb {
namespace {

class StudyPlanTest : public PerTestDirectoryTest {
 protected:
  StudyOptions Options(StudyPhase phase) const {
    StudyOptions options;
    options.phase = phase;
    options.output_dir = dir_.string();
    return options;
  }
};

TEST_F(StudyPlanTest, PhaseOneIsEverySixteenConfigurationsOnFourTracksWithThreeLoops) {
  const StudyPlan plan = PlanStudy(Options(StudyPhase::kPhase1));
  EXPECT_EQ(plan.tracks, (std::vector<std::string>{"line", "u_shape", "circle", "eight"}));
  ASSERT_EQ(plan.configurations.size(), 16u);
  EXPECT_EQ(plan.configurations.front(), "N1");
  EXPECT_EQ(plan.configurations.back(), "S8");
  EXPECT_EQ(plan.loops, 3);
  EXPECT_EQ(plan.seeds, (std::vector<uint64_t>{1}));
  ASSERT_EQ(plan.datasets.size(), 4u);  // one recording per track, replayed for every configuration
  EXPECT_EQ(DatasetFileName(plan.datasets[2]), "circle_3loops_seed1.mcap");
}

TEST_F(StudyPlanTest, PhaseTwoTakesTheBestFourOfPhaseOneFromTheSameFolder) {
  StudyOptions options = Options(StudyPhase::kPhase2);
  options.seed = 10;
  EXPECT_EQ(PlanStudy(options).configurations, (std::vector<std::string>{"S1", "S2", "N3", "S6"}))
      << "without a phase-1 result, the thesis's own choice";

  std::filesystem::create_directories(dir_ / "phase1");
  nlohmann::json previous;
  for (const char* c : {"N7", "S3", "N1", "S8", "N2"}) previous["ranking"].push_back({{"config", c}});
  std::ofstream(dir_ / "phase1" / "study.json") << previous.dump();
  const StudyPlan plan = PlanStudy(options);
  EXPECT_EQ(plan.configurations, (std::vector<std::string>{"N7", "S3", "N1", "S8"}));
  EXPECT_EQ(plan.seeds, (std::vector<uint64_t>{10, 11, 12, 13, 14}));
  EXPECT_EQ(plan.datasets.size(), 20u);
}

TEST_F(StudyPlanTest, TheFinalTestRunsTheBestConfigurationForFiveLoopsAndAddsTheRandomTrack) {
  const StudyPlan plan = PlanStudy(Options(StudyPhase::kFinal));
  EXPECT_EQ(plan.configurations, (std::vector<std::string>{"S2"}));
  EXPECT_EQ(plan.loops, 5);
  EXPECT_EQ(plan.tracks.back(), "random");
}

TEST_F(StudyPlanTest, TheFaultStudyRunsS2WithNoneFourEightSixteenFaultyWhiskersALostArrayAndEightFaultyMasts) {
  const StudyPlan plan = PlanStudy(Options(StudyPhase::kFaults));
  EXPECT_EQ(plan.configurations, (std::vector<std::string>{"S2"}));
  ASSERT_EQ(plan.fault_cases.size(), 6u);
  EXPECT_EQ(plan.fault_cases[0].name, "none");
  EXPECT_TRUE(plan.fault_cases[0].replay_faults.empty());
  const WhiskerMask s2 = ParseWhiskerConfiguration("S2");
  for (size_t i = 1; i <= 3; ++i) {
    const SensorFaultPlan& faults = plan.fault_cases[i].replay_faults;
    EXPECT_EQ(faults.faults.size(), size_t{4} << (i - 1)) << plan.fault_cases[i].name;
    for (const SensorFault& f : faults.faults) EXPECT_TRUE(s2.test(static_cast<size_t>(f.target))) << f.target;
  }
  ASSERT_EQ(plan.fault_cases[4].replay_faults.faults.size(), 1u);
  EXPECT_EQ(plan.fault_cases[4].replay_faults.faults[0].kind, SensorFaultKind::kArrayLost);

  // The masts are simulated: no replay faults, a recording of their own per track.
  const FaultCase& masts = plan.fault_cases[5];
  EXPECT_EQ(masts.name, "8 masts");
  EXPECT_TRUE(masts.replay_faults.empty());
  const SensorFaultPlan mast_plan = ParseSensorFaultPlan(masts.mast_faults, 0);
  ASSERT_EQ(mast_plan.faults.size(), 8u);
  int broken = 0;
  for (const SensorFault& f : mast_plan.faults) {
    EXPECT_TRUE(IsMechanical(f.kind));
    EXPECT_TRUE(s2.test(static_cast<size_t>(f.target))) << f.target;
    broken += f.kind == SensorFaultKind::kBrokenMast;
  }
  EXPECT_EQ(broken, 4);
  ASSERT_EQ(plan.datasets.size(), 2 * plan.tracks.size());
  EXPECT_EQ(plan.datasets.back().mast_faults, masts.mast_faults);
  EXPECT_NE(DatasetFileName(plan.datasets.back()), DatasetFileName(plan.datasets.front()));
}

TEST_F(StudyPlanTest, WithPerAxisHingesEveryRecordingOfTheStudyHasThemAndAFileOfItsOwn) {
  StudyOptions options = Options(StudyPhase::kFaults);
  options.per_axis_hinge = true;
  const StudyPlan plan = PlanStudy(options);
  ASSERT_EQ(plan.datasets.size(), 8u);  // four tracks, healthy and with faulty masts
  for (const DatasetKey& key : plan.datasets) {
    EXPECT_TRUE(key.per_axis_hinge) << DatasetFileName(key);
    const std::string name = DatasetFileName(key);
    EXPECT_EQ(name.substr(name.size() - std::string("_per_axis.mcap").size()), "_per_axis.mcap");
  }
  EXPECT_FALSE(PlanStudy(Options(StudyPhase::kFaults)).datasets.back().per_axis_hinge);
}

TEST(DatasetFileNameTest, NamesARecordingByTrackLoopsAndSeedAndByItsFaultyMastsOrItsCalibrationPlace) {
  EXPECT_EQ(DatasetFileName({"circle", 3, 1, "", ""}), "circle_3loops_seed1.mcap");
  const std::string masts = DatasetFileName({"circle", 3, 1, "broken:12@30.5,stuck:40@10", ""});
  EXPECT_EQ(masts.rfind("circle_3loops_seed1_2masts_", 0), 0u) << masts;
  EXPECT_EQ(masts.size(), std::string("circle_3loops_seed1_2masts_0123456789.mcap").size()) << masts;
  EXPECT_NE(masts, DatasetFileName({"circle", 3, 1, "broken:12@30.5,stuck:40@11", ""}));
  EXPECT_EQ(DatasetFileName({"spin", 1, 2, "", "B1"}), "spin_B1_seed2.mcap");
  EXPECT_EQ(DatasetFileName({"eight", 3, 1, "", "", true}), "eight_3loops_seed1_per_axis.mcap");
}

TEST_F(StudyPlanTest, RejectsAnUnknownTrackConfigurationOrEstimatorBeforeAnyWork) {
  StudyOptions options = Options(StudyPhase::kPhase1);
  options.tracks = {"zigzag"};
  EXPECT_THROW(PlanStudy(options), std::invalid_argument);
  options.tracks = {"spin"};  // a calibration manoeuvre, not a study track
  EXPECT_THROW(PlanStudy(options), std::invalid_argument);
  options.tracks = {};
  options.configurations = {"N9"};
  EXPECT_THROW(PlanStudy(options), std::invalid_argument);
  options.configurations = {"S2", "S2"};
  EXPECT_THROW(PlanStudy(options), std::invalid_argument);
  options.configurations = {};
  options.estimators = {"magic"};
  EXPECT_THROW(PlanStudy(options), std::invalid_argument);
  options.estimators = {"odometry"};
  options.jobs = 0;
  EXPECT_THROW(PlanStudy(options), std::invalid_argument);
}

nlohmann::json RunRecordOf(const std::string& track, const std::string& config, const std::string& estimator,
                   double difference_pct) {
  return {{"track", track}, {"config", config}, {"estimator", estimator}, {"difference_pct", difference_pct}};
}

TEST(RankConfigurations, PlacesPerTrackByDifferenceThenOrdersByAveragePlace) {
  StudyPlan plan;
  plan.tracks = {"line", "circle"};
  plan.configurations = {"N1", "N2", "N3"};
  const nlohmann::json runs = {RunRecordOf("line", "N1", "core", 10.0),  RunRecordOf("line", "N2", "core", 30.0),
                               RunRecordOf("line", "N3", "core", 20.0),  RunRecordOf("circle", "N1", "core", 50.0),
                               RunRecordOf("circle", "N2", "core", 40.0), RunRecordOf("circle", "N3", "core", -5.0),
                               // another estimator and a second seed of N3 on the line
                               RunRecordOf("line", "N1", "thesis", 99.0), RunRecordOf("line", "N3", "core", 40.0)};
  const std::vector<RankedConfiguration> ranked = RankConfigurations(plan, runs, "core", "difference_pct");
  ASSERT_EQ(ranked.size(), 3u);
  // line: N2 has 30 %, N3 the mean of its two seeds, also 30 %: the tie keeps the plan order.
  EXPECT_DOUBLE_EQ(ranked[0].difference_pct.at("line"), 30.0);
  EXPECT_EQ(ranked[0].configuration, "N2");  // places line 1, circle 2: average 1.5, mean 35 %
  EXPECT_EQ(ranked[0].place.at("line"), 1);
  EXPECT_EQ(ranked[0].place.at("circle"), 2);
  EXPECT_DOUBLE_EQ(ranked[0].average_place, 1.5);
  EXPECT_DOUBLE_EQ(ranked[0].average_difference_pct, 35.0);
  EXPECT_EQ(ranked[1].configuration, "N1");  // line 3, circle 1: average 2, mean 30 %
  EXPECT_DOUBLE_EQ(ranked[1].average_place, 2.0);
  EXPECT_EQ(ranked[2].configuration, "N3");  // line 2, circle 3: average 2.5
  EXPECT_DOUBLE_EQ(ranked[2].difference_pct.at("line"), 30.0);
  EXPECT_DOUBLE_EQ(ranked[2].average_place, 2.5);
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

}  // namespace
}  // namespace wb
