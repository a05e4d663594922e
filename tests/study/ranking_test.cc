// The thesis's ranking of configurations (study/ranking.h).

#include "study/ranking.h"

#include <gtest/gtest.h>

#include <cmath>

namespace wb {
namespace {

StudyRunRecord RunOf(const std::string& track, const std::string& config, const std::string& estimator,
                     double difference_pct, double centralized_difference_pct = 0.0, uint64_t seed = 0) {
  StudyRunRecord r;
  r.track = track;
  r.config = config;
  r.estimator = estimator;
  r.difference_pct = difference_pct;
  r.centralized_difference_pct = centralized_difference_pct;
  r.seed = seed;
  return r;
}

// Seed s (1..n) of `config` on the line and the circle: average[s - 1] over the
// two tracks, the line `spread[s - 1]` above it and the circle as far below.
void AddSeeds(const std::string& config, const std::vector<double>& average, const std::vector<double>& spread,
              std::vector<StudyRunRecord>* runs) {
  for (size_t i = 0; i < average.size(); ++i) {
    runs->push_back(RunOf("line", config, "core", average[i] + spread[i], 0.0, i + 1));
    runs->push_back(RunOf("circle", config, "core", average[i] - spread[i], 0.0, i + 1));
  }
}

StudyPlan Plan() {
  StudyPlan plan;
  plan.tracks = {"line", "circle"};
  plan.configurations = {"N1", "N2", "N3"};
  return plan;
}

TEST(StudyRanking, PlacesPerTrackByDifferenceThenOrdersByAveragePlace) {
  const std::vector<StudyRunRecord> runs = {RunOf("line", "N1", "core", 10.0),   RunOf("line", "N2", "core", 30.0),
                                            RunOf("line", "N3", "core", 20.0),   RunOf("circle", "N1", "core", 50.0),
                                            RunOf("circle", "N2", "core", 40.0), RunOf("circle", "N3", "core", -5.0),
                                            // another estimator and a second seed of N3 on the line
                                            RunOf("line", "N1", "thesis", 99.0), RunOf("line", "N3", "core", 40.0)};
  const std::vector<RankedConfiguration> ranked = RankConfigurations(Plan(), runs, "core", RankingKey::kDifference);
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

TEST(StudyRanking, TheCentralizedKeyRanksByTheCentralizedDifferenceAlone) {
  // By the final loop's difference N1 leads everywhere; centralized, N3 does.
  const std::vector<StudyRunRecord> runs = {RunOf("line", "N1", "core", 30.0, 1.0),  RunOf("line", "N2", "core", 20.0, 2.0),
                                            RunOf("line", "N3", "core", 10.0, 3.0),  RunOf("circle", "N1", "core", 30.0, 1.0),
                                            RunOf("circle", "N2", "core", 20.0, 2.0), RunOf("circle", "N3", "core", 10.0, 3.0)};
  EXPECT_EQ(RankConfigurations(Plan(), runs, "core", RankingKey::kDifference).front().configuration, "N1");
  const std::vector<RankedConfiguration> central =
      RankConfigurations(Plan(), runs, "core", RankingKey::kCentralizedDifference);
  EXPECT_EQ(central.front().configuration, "N3");
  EXPECT_DOUBLE_EQ(central.front().average_difference_pct, 3.0);
  EXPECT_EQ(central.back().configuration, "N1");
}

// Seeds 1-5. Per seed, over the tracks, N1 averages 20, 22, 18, 25, 15; N2 is
// d = -2, -4, 0, -3, -1 below it, N3 d' = -5, 3, -4, 2, -1 below N2; the tracks'
// spreads differ per configuration and cancel in the average.
// N2 - N1: mean -2, deviations 0, -2, 2, -1, 1, s^2 = 10 / 4 = 2.5,
//   half width t(0.975, 4) sqrt(2.5 / 5) = 2.776445 x 0.7071068 = 1.963243:
//   -3.963243 to -0.036757, below 0: worse.
// N3 - N2: mean -1, deviations -4, 4, -3, 3, 0, s^2 = 50 / 4 = 12.5,
//   half width 2.776445 x sqrt(12.5 / 5) = 2.776445 x 1.5811388 = 4.389946:
//   -5.389946 to 3.389946, around 0: not distinguishable.
std::vector<StudyRunRecord> FiveSeedsOfThreeConfigurations() {
  const std::vector<double> n1 = {20, 22, 18, 25, 15};
  const std::vector<double> n2 = {18, 18, 18, 22, 14};
  const std::vector<double> n3 = {13, 21, 14, 24, 13};
  std::vector<StudyRunRecord> runs;
  AddSeeds("N1", n1, {5, 5, 5, 5, 5}, &runs);
  AddSeeds("N2", n2, {6, 4, 7, 5, 8}, &runs);
  AddSeeds("N3", n3, {5, 2, 6, 5, 4}, &runs);
  runs.push_back(RunOf("line", "N3", "thesis", 99.0, 0.0, 1));  // another estimator: left out
  return runs;
}

StudyPlan FiveSeedPlan() {
  StudyPlan plan = Plan();
  plan.seeds = {1, 2, 3, 4, 5};
  return plan;
}

TEST(StudyRanking, ComparesEachConfigurationWithTheOneAbovePairedOverTheSeeds) {
  const std::vector<RankedConfiguration> ranked =
      RankConfigurations(FiveSeedPlan(), FiveSeedsOfThreeConfigurations(), "core", RankingKey::kDifference);
  ASSERT_EQ(ranked.size(), 3u);
  EXPECT_EQ(ranked[0].configuration, "N1");
  EXPECT_FALSE(ranked[0].versus_above.has_value());  // nothing above the first
  ASSERT_EQ(ranked[1].configuration, "N2");
  ASSERT_TRUE(ranked[1].versus_above.has_value());
  const MeanWithInterval& n2 = ranked[1].versus_above->difference_pct;
  EXPECT_EQ(n2.n, 5);
  EXPECT_NEAR(n2.mean, -2.0, 1e-9);
  EXPECT_NEAR(n2.stddev, std::sqrt(2.5), 1e-9);
  EXPECT_NEAR(n2.ci95_low, -3.963243, 1e-6);
  EXPECT_NEAR(n2.ci95_high, -0.036757, 1e-6);
  EXPECT_EQ(ranked[1].versus_above->verdict, VersusAbove::Verdict::kWorse);
  ASSERT_EQ(ranked[2].configuration, "N3");
  ASSERT_TRUE(ranked[2].versus_above.has_value());
  const MeanWithInterval& n3 = ranked[2].versus_above->difference_pct;
  EXPECT_NEAR(n3.mean, -1.0, 1e-9);
  EXPECT_NEAR(n3.ci95_low, -5.389946, 1e-6);
  EXPECT_NEAR(n3.ci95_high, 3.389946, 1e-6);
  EXPECT_EQ(ranked[2].versus_above->verdict, VersusAbove::Verdict::kNotDistinguishable);
}

// Places put N1 first (line and circle beat N2 by 1 point), but N2's eight is so
// much better that over the tracks it beats N1 on every seed.
TEST(StudyRanking, SaysBetterWhenTheOneBelowBeatsTheOneAboveOnAverageOnEverySeed) {
  StudyPlan plan;
  plan.tracks = {"line", "circle", "eight"};
  plan.configurations = {"N1", "N2"};
  plan.seeds = {1, 2, 3};
  std::vector<StudyRunRecord> runs;
  for (uint64_t seed = 1; seed <= 3; ++seed) {
    for (const char* track : {"line", "circle", "eight"}) runs.push_back(RunOf(track, "N1", "core", 10.0, 0.0, seed));
    runs.push_back(RunOf("line", "N2", "core", 9.0, 0.0, seed));
    runs.push_back(RunOf("circle", "N2", "core", 9.0, 0.0, seed));
    runs.push_back(RunOf("eight", "N2", "core", 100.0 + seed, 0.0, seed));
  }
  const std::vector<RankedConfiguration> ranked = RankConfigurations(plan, runs, "core", RankingKey::kDifference);
  ASSERT_EQ(ranked[1].configuration, "N2");
  ASSERT_TRUE(ranked[1].versus_above.has_value());
  EXPECT_NEAR(ranked[1].versus_above->difference_pct.mean, (118.0 + 2.0) / 3.0 - 10.0, 1e-9);
  EXPECT_EQ(ranked[1].versus_above->verdict, VersusAbove::Verdict::kBetter);
}

TEST(StudyRanking, OneSeedComparesNothing) {
  StudyPlan plan = Plan();
  plan.seeds = {1};
  const std::vector<RankedConfiguration> ranked =
      RankConfigurations(plan, FiveSeedsOfThreeConfigurations(), "core", RankingKey::kDifference);
  for (const RankedConfiguration& r : ranked) EXPECT_FALSE(r.versus_above.has_value()) << r.configuration;
}

TEST(StudyRanking, StudyJsonHoldsThePairedComparisonAndItsVerdict) {
  const std::vector<RankedConfiguration> ranked =
      RankConfigurations(FiveSeedPlan(), FiveSeedsOfThreeConfigurations(), "core", RankingKey::kDifference);
  const nlohmann::json json = ToJson(ranked);
  EXPECT_FALSE(json[0].contains("versus_above"));
  EXPECT_EQ(json[1]["versus_above"]["seeds"], 5);
  EXPECT_NEAR(json[1]["versus_above"]["mean_difference_pct"].get<double>(), -2.0, 1e-9);
  EXPECT_NEAR(json[1]["versus_above"]["ci95_difference_pct"][1].get<double>(), -0.036757, 1e-6);
  EXPECT_EQ(json[1]["versus_above"]["verdict"], "worse");
  EXPECT_EQ(json[2]["versus_above"]["verdict"], "not distinguishable");
}

TEST(StudyRanking, StudyJsonHoldsEachConfigurationsDifferencesPlacesAndAverages) {
  RankedConfiguration r;
  r.configuration = "S2";
  r.difference_pct = {{"line", 12.5}};
  r.place = {{"line", 1}};
  r.average_difference_pct = 12.5;
  r.average_place = 1.0;
  EXPECT_EQ(ToJson(std::vector<RankedConfiguration>{r}),
            nlohmann::json::parse(R"([{"config": "S2", "difference_pct": {"line": 12.5}, "place": {"line": 1},
                                       "average_difference_pct": 12.5, "average_place": 1.0}])"));
}

}  // namespace
}  // namespace wb
