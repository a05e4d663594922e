// Statistics over seeds (study/seed_statistics.h) on samples whose answer is
// known: Student's t interval, worst seed, runs beating odometry.

#include "study/seed_statistics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace wb {
namespace {

TEST(MeanAndInterval, IsStudentsTIntervalOfTheMean) {
  // mean 3, s = sqrt(2.5), t(0.975, 4) = 2.776445: half width 1.963243.
  const MeanWithInterval m = MeanAndInterval({1, 2, 3, 4, 5});
  EXPECT_EQ(m.n, 5);
  EXPECT_DOUBLE_EQ(m.mean, 3.0);
  EXPECT_NEAR(m.stddev, 1.5811388, 1e-7);
  EXPECT_NEAR(m.ci95_low, 3.0 - 1.963243, 1e-6);
  EXPECT_NEAR(m.ci95_high, 3.0 + 1.963243, 1e-6);
}

TEST(MeanAndInterval, OfTwoValuesIsWideAsTheTQuantileOfOneDegreeOfFreedomSays) {
  // t(0.975, 1) = 12.706205; s = sqrt(2) for {0, 2}: half width 12.706205.
  const MeanWithInterval m = MeanAndInterval({0, 2});
  EXPECT_NEAR(m.ci95_high - m.mean, 12.706205, 1e-6);
}

TEST(MeanAndInterval, OfOneValueHasNoInterval) {
  const MeanWithInterval m = MeanAndInterval({7});
  EXPECT_DOUBLE_EQ(m.mean, 7.0);
  EXPECT_TRUE(std::isnan(m.stddev));
  EXPECT_TRUE(std::isnan(m.ci95_low));
  EXPECT_THROW(MeanAndInterval({}), std::invalid_argument);
}

StudyRunRecord CoreRun(const std::string& config, uint64_t seed, double difference_pct) {
  StudyRunRecord r;
  r.track = "line";
  r.config = config;
  r.estimator = "core";
  r.seed = seed;
  r.difference_pct = difference_pct;
  return r;
}

// core on the line in S2 and N3, seeds 100-102.
StudyPlan LinePlan() {
  StudyPlan plan;
  plan.tracks = {"line"};
  plan.configurations = {"S2", "N3"};
  plan.estimators = {"core"};
  plan.seeds = {100, 101, 102};
  plan.fault_cases = {{"none", {}, ""}};
  return plan;
}

TEST(StatisticsOverSeeds, GroupsCellsTracksAndEstimatorsWithTheWorstSeed) {
  const StudyPlan plan = LinePlan();
  const std::vector<StudyRunRecord> runs = {CoreRun("S2", 100, 50), CoreRun("N3", 100, 30), CoreRun("S2", 101, 60),
                                            CoreRun("N3", 101, -10), CoreRun("S2", 102, 40), CoreRun("N3", 102, 20)};
  const std::vector<SeedStatistics> s = StatisticsOverSeeds(plan, runs);
  ASSERT_EQ(s.size(), 4u);  // S2, N3, line over both, every track
  EXPECT_EQ(s[0].config, "S2");
  EXPECT_DOUBLE_EQ(s[0].difference_pct.mean, 50.0);
  EXPECT_EQ(s[0].worst_seed, 102u);
  EXPECT_EQ(s[1].runs_better_than_odometry, 2);
  EXPECT_EQ(s[1].worst_seed, 101u);
  EXPECT_DOUBLE_EQ(s[1].worst_difference_pct, -10.0);
  // Per seed the mean over S2 and N3: 40, 25, 30.
  EXPECT_EQ(s[2].track, "line");
  EXPECT_EQ(s[2].config, "");
  EXPECT_NEAR(s[2].difference_pct.mean, 95.0 / 3.0, 1e-12);
  EXPECT_EQ(s[2].worst_seed, 101u);
  EXPECT_EQ(s[2].runs, 6);
  EXPECT_EQ(s[2].runs_better_than_odometry, 5);
  EXPECT_EQ(s[3].track, "");
}

TEST(StatisticsOverSeeds, KeepsEachSeedsValueTheMeanIsOver) {
  const StudyPlan plan = LinePlan();
  // Seed 101 ran S2 only.
  const std::vector<StudyRunRecord> runs = {CoreRun("S2", 100, 50), CoreRun("N3", 100, 30), CoreRun("S2", 101, 60),
                                            CoreRun("S2", 102, 40), CoreRun("N3", 102, 20)};
  const std::vector<SeedStatistics> s = StatisticsOverSeeds(plan, runs);
  ASSERT_EQ(s.size(), 4u);
  const SeedStatistics& line = s[2];  // over both configurations
  ASSERT_EQ(line.per_seed.size(), 3u);
  EXPECT_EQ(line.per_seed[0].seed, 100u);
  EXPECT_DOUBLE_EQ(line.per_seed[0].difference_pct, 40.0);
  EXPECT_EQ(line.per_seed[1].seed, 101u);
  EXPECT_DOUBLE_EQ(line.per_seed[1].difference_pct, 60.0);
  EXPECT_DOUBLE_EQ(line.per_seed[2].difference_pct, 30.0);
  EXPECT_DOUBLE_EQ(line.difference_pct.mean, 130.0 / 3.0);
  ASSERT_EQ(s[1].per_seed.size(), 2u);  // N3: seeds 100 and 102
  EXPECT_EQ(s[1].per_seed[1].seed, 102u);
}

}  // namespace
}  // namespace wb
