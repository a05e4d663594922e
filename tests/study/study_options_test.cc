// The rules of StudyOptions (study/study_options.h), one test each, and the
// phases' names.

#include "study/study_options.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "study/study_plan.h"

namespace wb {
namespace {

std::string WhyNotValid(const StudyOptions& options) {
  std::string why;
  EXPECT_FALSE(options.IsValid(&why));
  return why;
}

TEST(StudyOptions, TheDefaultsAreValid) {
  std::string why;
  EXPECT_TRUE(StudyOptions{}.IsValid(&why)) << why;
  StudyOptions faults;
  faults.phase = StudyPhase::kFaults;
  faults.configurations = {"S2"};
  EXPECT_TRUE(faults.IsValid(&why)) << why;
}

TEST(StudyOptions, LoopsAreThePhasesDefaultOrOneToTwenty) {
  StudyOptions options;
  options.loops = 21;
  EXPECT_EQ(WhyNotValid(options), "loops must be 0 (the phase's default) or 1..20, got 21");
}

TEST(StudyOptions, NoSeedIsListedTwice) {
  StudyOptions options;
  options.seeds = {100, 101, 100};
  EXPECT_EQ(WhyNotValid(options), "seeds list 100 twice");
}

TEST(StudyOptions, TheShardIsOneOfTheShards) {
  StudyOptions options;
  options.shard = {5, 4};
  EXPECT_EQ(WhyNotValid(options), "shard: index must be 1..4, got 5");
  options.shard = {1, 0};
  EXPECT_EQ(WhyNotValid(options), "shard: count must be at least 1, got 0");
}

TEST(StudyOptions, AtLeastOneJobRuns) {
  StudyOptions options;
  options.jobs = 0;
  EXPECT_EQ(WhyNotValid(options), "jobs must be at least 1, got 0");
}

TEST(StudyOptions, TheOutputFolderHasAName) {
  StudyOptions options;
  options.output_dir = "";
  EXPECT_EQ(WhyNotValid(options), "output_dir must name a folder, got an empty name");
}

TEST(StudyOptions, AtLeastOneEstimatorRuns) {
  StudyOptions options;
  options.estimators = {};
  EXPECT_EQ(WhyNotValid(options), "estimators must name at least one estimator, got none");
}

TEST(StudyOptions, NoTrackIsListedTwice) {
  StudyOptions options;
  options.tracks = {"line", "circle", "line"};
  EXPECT_EQ(WhyNotValid(options), "tracks list 'line' twice");
}

TEST(StudyOptions, NoConfigurationIsListedTwice) {
  StudyOptions options;
  options.configurations = {"S2", "S2"};
  EXPECT_EQ(WhyNotValid(options), "configurations list 'S2' twice");
}

TEST(StudyOptions, NoEstimatorIsListedTwice) {
  StudyOptions options;
  options.estimators = {"core", "odometry", "core"};
  EXPECT_EQ(WhyNotValid(options), "estimators list 'core' twice");
}

TEST(StudyOptions, TheFaultStudyRunsOneConfiguration) {
  StudyOptions options;
  options.phase = StudyPhase::kFaults;
  options.configurations = {"S2", "N3"};
  EXPECT_EQ(WhyNotValid(options), "configurations must be at most one in the fault study, got 2");
}

TEST(StudyOptions, PlanningOptionsThatAreNotValidThrowWithTheRule) {
  StudyOptions options;
  options.jobs = 0;
  try {
    PlanStudy(options);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "study: jobs must be at least 1, got 0");
  }
}

TEST(StudyOptions, APhaseIsNamedAsOnTheCommandLineAndFoldersAsInStudyJson) {
  EXPECT_EQ(ParseStudyPhase("1"), StudyPhase::kPhase1);
  EXPECT_EQ(ParseStudyPhase("faults"), StudyPhase::kFaults);
  EXPECT_EQ(StudyPhaseName(ParseStudyPhase("2")), "phase2");
  EXPECT_EQ(StudyPhaseName(ParseStudyPhase("final")), "final");
  EXPECT_THROW(ParseStudyPhase("3"), std::invalid_argument);
}

}  // namespace
}  // namespace wb
