// A study run's record from a replay's result.json (study/study_record.h).

#include "study/study_record.h"

#include <gtest/gtest.h>

#include <cmath>

namespace wb {
namespace {

nlohmann::json LoopResult(int loop, double odom_m, double est_m, double odom_central_m, double est_central_m,
                          double difference_pct) {
  return {{"loop", loop},
          {"odometry", {{"rmse_m", odom_m}, {"centralized_rmse_m", odom_central_m}}},
          {"estimate", {{"rmse_m", est_m}, {"centralized_rmse_m", est_central_m}}},
          {"difference_pct", difference_pct}};
}

// The parts of a result.json a record reads: two loops, one whisker declared
// faulty and one only with excluded readings, no tip in contact.
nlohmann::json ResultJson() {
  return {{"per_loop", {LoopResult(1, 0.2, 0.1, 0.18, 0.09, 50.0), LoopResult(2, 0.4, 0.1, 0.3, 0.15, 75.0)}},
          {"sensor_faults",
           {{"per_whisker",
             {{{"whisker", 3}, {"declared", {{{"kind", "frozen"}, {"stamp_s", 12.0}}}}},
              {{"whisker", 5}, {"declared", nlohmann::json::array()}}}}}},
          {"loop_closures",
           {{"accepted", 4},
            {"rejected", 2},
            {"false", 1},
            {"beyond_strict", 2},
            {"error",
             {{"median_m", 0.02}, {"p95_m", 0.2}, {"max_m", 0.25}, {"median_deg", 0.5}, {"p95_deg", 2.0},
              {"max_deg", 3.0}}}}},
          {"revisit_merges",
           {{"accepted", 9},
            {"false", 0},
            {"beyond_strict", 1},
            {"error",
             {{"median_m", 0.01}, {"p95_m", 0.04}, {"max_m", 0.06}, {"median_deg", 0.1}, {"p95_deg", 0.5},
              {"max_deg", 0.9}}}}},
          {"tip_error", {{"median_m", nullptr}}},
          {"map_points", 1234},
          {"dataset", {{"sha256", "ab12"}}}};
}

const StudyCell kCell{"circle", 7, "S2", "core", 1, "4 whiskers"};

TEST(StudyRecord, TakesTheFinalLoopsErrorsAndCountsOnlyTheWhiskersDeclaredFaulty) {
  const StudyRunRecord r = StudyRunRecordOfResult(kCell, 2, ResultJson());
  EXPECT_EQ(r.track, "circle");
  EXPECT_EQ(r.faults, "4 whiskers");
  EXPECT_EQ(r.config, "S2");
  EXPECT_EQ(r.estimator, "core");
  EXPECT_EQ(r.seed, 7u);
  EXPECT_EQ(r.loops, 2);
  EXPECT_EQ(r.whiskers_declared_faulty, 1);
  ASSERT_EQ(r.per_loop.size(), 2u);
  EXPECT_EQ(r.per_loop[0].loop, 1);
  EXPECT_DOUBLE_EQ(r.per_loop[0].odom_rmse_m, 0.2);
  EXPECT_DOUBLE_EQ(r.odom_rmse_m, 0.4);
  EXPECT_DOUBLE_EQ(r.est_rmse_m, 0.1);
  EXPECT_DOUBLE_EQ(r.difference_pct, 75.0);
  EXPECT_DOUBLE_EQ(r.odom_centralized_rmse_m, 0.3);
  EXPECT_DOUBLE_EQ(r.est_centralized_rmse_m, 0.15);
  EXPECT_EQ(r.closures_accepted, 4);
  EXPECT_EQ(r.closures_rejected, 2);
  EXPECT_EQ(r.closures_false, 1);
  EXPECT_EQ(r.map_points, 1234u);
  EXPECT_EQ(r.dataset_sha256, "ab12");
  EXPECT_EQ(r.run_dir, "runs/circle/S2_core_seed7_faults_4_whiskers");
}

TEST(StudyRecord, TheCentralizedDifferenceIsOfTheFinalLoopsCentralizedErrors) {
  // (0.3 - 0.15) / 0.3: the replay gives no centralized difference of its own.
  EXPECT_DOUBLE_EQ(StudyRunRecordOfResult(kCell, 2, ResultJson()).centralized_difference_pct, 50.0);
}

TEST(StudyRecord, ATipErrorNotMeasuredIsNaNAndNullInStudyJson) {
  const StudyRunRecord r = StudyRunRecordOfResult(kCell, 2, ResultJson());
  EXPECT_TRUE(std::isnan(r.tip_error_median_m));
  EXPECT_TRUE(nlohmann::json::parse(ToJson(r).dump())["tip_error_median_m"].is_null());
}

TEST(StudyRecord, StudyJsonNamesEveryFieldAsOtherToolsReadIt) {
  const nlohmann::json expected = nlohmann::json::parse(R"({
    "track": "circle", "faults": "4 whiskers", "whiskers_declared_faulty": 1, "config": "S2",
    "estimator": "core", "seed": 7, "loops": 2,
    "odom_rmse_m": 0.4, "est_rmse_m": 0.1, "difference_pct": 75.0,
    "odom_centralized_rmse_m": 0.3, "est_centralized_rmse_m": 0.15, "centralized_difference_pct": 50.0,
    "per_loop": [
      {"loop": 1, "odom_rmse_m": 0.2, "est_rmse_m": 0.1, "odom_centralized_rmse_m": 0.18,
       "est_centralized_rmse_m": 0.09, "difference_pct": 50.0},
      {"loop": 2, "odom_rmse_m": 0.4, "est_rmse_m": 0.1, "odom_centralized_rmse_m": 0.3,
       "est_centralized_rmse_m": 0.15, "difference_pct": 75.0}],
    "loop_closures": {"accepted": 4, "rejected": 2, "false": 1, "beyond_strict": 2,
                      "error": {"median_m": 0.02, "p95_m": 0.2, "max_m": 0.25,
                                "median_deg": 0.5, "p95_deg": 2.0, "max_deg": 3.0}},
    "revisit_merges": {"merged": 9, "false": 0, "beyond_strict": 1,
                       "error": {"median_m": 0.01, "p95_m": 0.04, "max_m": 0.06,
                                 "median_deg": 0.1, "p95_deg": 0.5, "max_deg": 0.9}},
    "tip_error_median_m": null, "map_points": 1234, "dataset_sha256": "ab12",
    "run_dir": "runs/circle/S2_core_seed7_faults_4_whiskers"})");
  EXPECT_EQ(ToJson(StudyRunRecordOfResult(kCell, 2, ResultJson())).dump(2), expected.dump(2));
}

TEST(StudyRecord, AResultReadBackFromItsFileGivesTheRecordOfTheFreshReplay) {
  nlohmann::json fresh = ResultJson();
  fresh["tip_error"]["median_m"] = std::nan("");  // in memory NaN, in the file null
  const nlohmann::json reread = nlohmann::json::parse(fresh.dump());
  EXPECT_EQ(ToJson(StudyRunRecordOfResult(kCell, 2, reread)).dump(), ToJson(StudyRunRecordOfResult(kCell, 2, fresh)).dump());
}

}  // namespace
}  // namespace wb
