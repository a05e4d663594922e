// ToJson of a RunResult is result.json: every key, number type and digit as
// the replay has always written them.

#include "replay/run_result.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "tests/replay/small_run_result.h"

namespace wb {
namespace {

using testing::SmallRun;

TEST(RunResultJson, HasEveryKeyOfResultJson) {
  const nlohmann::json j = ToJson(SmallRun());
  std::vector<std::string> keys;
  for (const auto& item : j.items()) keys.push_back(item.key());
  EXPECT_EQ(keys, (std::vector<std::string>{"ape", "build_id", "configuration", "dataset", "difference_pct",
                                            "enabled_whiskers", "est_rmse_m", "estimator", "estimator_overrides",
                                            "estimator_parameters", "estimator_statistics", "frames",
                                            "loop_closures", "map_points", "odom_rmse_m", "parameters",
                                            "per_loop", "revisit_merges", "rpe", "sensor_faults", "tip_error",
                                            "whiskerbench_version"}));
}

TEST(RunResultJson, ScoresRevisitMergesLikeLoopClosuresButWithoutRejections) {
  const nlohmann::json j = ToJson(SmallRun());
  for (const char* key : {"accepted", "false", "beyond_strict", "each", "error", "false_if_beyond"}) {
    EXPECT_TRUE(j["revisit_merges"].contains(key)) << key;
  }
  EXPECT_FALSE(j["revisit_merges"].contains("rejected"));
}

TEST(RunResultJson, WritesTheProvenanceAndTheOptions) {
  const nlohmann::json j = ToJson(SmallRun());
  EXPECT_EQ(j["dataset"].dump(),
            R"({"library":"whiskerbench 0.1.0","loops":2,"path":"d.mcap","seed":7,"sensor_rate_hz":100.0,)"
            R"("sha256":"abc","track":"circle"})");
  EXPECT_EQ(j["parameters"].dump(),
            R"({"contact_threshold_sigmas":5.0,"map_voxel_size_m":0.01,"zeroing_frames":10})");
  EXPECT_EQ(j["frames"].dump() + " " + j["enabled_whiskers"].dump() + " " + j["map_points"].dump(), "300 24 42");
  EXPECT_EQ(j["estimator_parameters"].dump(), R"({"place_threshold":1.0})");
  EXPECT_EQ(j["estimator_statistics"].dump(), R"({"nodes":12})");
}

TEST(RunResultJson, WritesEachLoopAndTheLastLoopsErrorsAtTheTop) {
  const nlohmann::json j = ToJson(SmallRun());
  const std::string odometry = R"({"centralized_rmse_m":0.1,"count":300,"rmse_m":0.2})";
  const std::string estimate = R"({"centralized_rmse_m":0.04,"count":300,"rmse_m":0.05})";
  EXPECT_EQ(j["per_loop"].dump(), R"([{"difference_pct":75.0,"end_s":3.0,"estimate":)" + estimate +
                                       R"(,"estimate_loop_only":)" + estimate + R"(,"loop":1,"odometry":)" +
                                       odometry + R"(,"odometry_loop_only":)" + odometry + "}]");
  EXPECT_EQ(j["odom_rmse_m"].dump() + " " + j["est_rmse_m"].dump() + " " + j["difference_pct"].dump(),
            "0.2 0.05 75.0");
}

TEST(RunResultJson, WritesApeRpeAndTipStatisticsWithoutTheSumOfSquares) {
  const nlohmann::json j = ToJson(SmallRun());
  EXPECT_EQ(j["rpe"]["odometry"].dump(),
            R"({"count":4,"max_m":2.0,"mean_m":0.5,"median_m":0.25,"min_m":0.0,"rmse_m":1.0,"std_m":0.125})");
  EXPECT_EQ(j["ape"]["estimate_se2_aligned"]["rmse_m"].get<double>(), 0.5);
  EXPECT_EQ(j["ape"]["estimate"]["rmse_m"].get<double>(), 2.0);
  EXPECT_EQ(j["tip_error"]["max_m"].get<double>(), 0.002);
}

TEST(RunResultJson, WritesEveryLoopClosureTheirErrorsAndTheThresholdsThatMakeOneFalseOrStrictlyOff) {
  EXPECT_EQ(ToJson(SmallRun())["loop_closures"].dump(),
            R"({"accepted":1,"beyond_strict":1,"each":[{"error_deg":1.0,"error_m":0.3,"false":true,"from_s":1.5,)"
            R"("to_s":2.5}],"error":{"max_deg":1.0,"max_m":0.3,"median_deg":1.0,"median_m":0.3,"p95_deg":1.0,)"
            R"("p95_m":0.3},"false":1,"false_if_beyond":{"rotation_deg":5.0,"translation_m":0.2},"rejected":2,)"
            R"("strict_if_beyond":{"rotation_deg":1.0,"translation_m":0.05}})");
}

TEST(RunResultJson, WritesTheInjectedFaultsAndWhatTheMonitorsDeclared) {
  EXPECT_EQ(ToJson(SmallRun())["sensor_faults"].dump(),
            R"({"detection":true,"dropped_frame_fraction":0.05,"dropped_frames":4,"excluded_readings":250,)"
            R"("injected":[{"kind":"frozen","start_s":5.0,"whisker":3},{"array":5,"kind":"array","start_s":10.0}],)"
            R"("per_whisker":[{"declared":[{"kind":"frozen","stamp_s":5.0200000000000005}],)"
            R"("excluded_readings":250,"whisker":3}]})");
}

TEST(RunResultJson, WritesEmptyListsAsEmptyArrays) {
  RunResult r = SmallRun();
  r.loop_closures = {};
  r.sensor_faults = {};
  const nlohmann::json j = ToJson(r);
  EXPECT_EQ(j["loop_closures"]["each"].dump(), "[]");
  EXPECT_EQ(j["sensor_faults"]["injected"].dump(), "[]");
  EXPECT_EQ(j["sensor_faults"]["per_whisker"].dump(), "[]");
}

}  // namespace
}  // namespace wb
