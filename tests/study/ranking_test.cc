// The thesis's ranking of configurations (study/ranking.h).

#include "study/ranking.h"

#include <gtest/gtest.h>

namespace wb {
namespace {

StudyRunRecord RunOf(const std::string& track, const std::string& config, const std::string& estimator,
                     double difference_pct, double centralized_difference_pct = 0.0) {
  StudyRunRecord r;
  r.track = track;
  r.config = config;
  r.estimator = estimator;
  r.difference_pct = difference_pct;
  r.centralized_difference_pct = centralized_difference_pct;
  return r;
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
