// Means over a study's runs (study/run_summary.h).

#include "study/run_summary.h"

#include <gtest/gtest.h>

namespace wb {
namespace {

StudyRunRecord RunOf(const std::string& track, const std::string& estimator, const std::string& faults,
                     double odom_m, double est_m, int accepted) {
  StudyRunRecord r;
  r.track = track;
  r.estimator = estimator;
  r.faults = faults;
  r.odom_rmse_m = odom_m;
  r.est_rmse_m = est_m;
  r.difference_pct = 100.0 * (odom_m - est_m) / odom_m;
  r.closures_accepted = accepted;
  r.closures_rejected = 1;
  return r;
}

const std::vector<StudyRunRecord> kRuns = {RunOf("line", "core", "none", 0.2, 0.1, 2), RunOf("line", "core", "none", 0.2, 0.3, 1),
                                           RunOf("line", "core", "4 whiskers", 0.2, 0.4, 5),
                                           RunOf("line", "thesis", "none", 0.2, 0.1, 7), RunOf("circle", "core", "none", 0.5, 0.1, 9)};

TEST(StudyRunSummary, AveragesTheRunsOfOneTrackAndEstimatorAndCountsThoseBelowOdometry) {
  const RunSummary r = SummariseRuns(kRuns, "line", "core");
  EXPECT_EQ(r.runs, 3);
  EXPECT_EQ(r.better_than_odometry, 1);
  EXPECT_DOUBLE_EQ(r.mean_odom_rmse_m, 0.2);
  EXPECT_DOUBLE_EQ(r.mean_est_rmse_m, (0.1 + 0.3 + 0.4) / 3.0);
  EXPECT_EQ(r.accepted, 8);
  EXPECT_EQ(r.rejected, 3);
}

TEST(StudyRunSummary, AFaultCaseKeepsOnlyItsRuns) {
  const RunSummary r = SummariseRuns(kRuns, "line", "core", std::string("none"));
  EXPECT_EQ(r.runs, 2);
  EXPECT_DOUBLE_EQ(r.mean_est_rmse_m, (0.1 + 0.3) / 2.0);
  EXPECT_NEAR(r.mean_difference_pct, (50.0 - 50.0) / 2.0, 1e-9);
}

TEST(StudyRunSummary, AnEmptyTrackSummarisesEveryTrack) {
  const RunSummary r = SummariseRuns(kRuns, "", "core", std::string("none"));
  EXPECT_EQ(r.runs, 3);
  EXPECT_DOUBLE_EQ(r.mean_est_rmse_m, (0.1 + 0.3 + 0.1) / 3.0);
  EXPECT_EQ(r.accepted, 12);
}

TEST(StudyRunSummary, NoRunsMeanZero) {
  const RunSummary r = SummariseRuns(kRuns, "eight", "core");
  EXPECT_EQ(r.runs, 0);
  EXPECT_EQ(r.mean_est_rmse_m, 0.0);
  EXPECT_EQ(Mean({}), 0.0);
}

}  // namespace
}  // namespace wb
