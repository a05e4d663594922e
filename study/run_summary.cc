#include "study/run_summary.h"

#include <cmath>

namespace wb {

double Mean(const std::vector<double>& values) {
  double sum = 0.0;
  for (double v : values) sum += v;
  return values.empty() ? 0.0 : sum / static_cast<double>(values.size());
}

RunSummary SummariseRuns(const std::vector<StudyRunRecord>& runs, const std::string& track,
                         const std::string& estimator, const std::optional<std::string>& faults) {
  RunSummary r;
  std::vector<double> odom, est, diff;
  for (const StudyRunRecord& run : runs) {
    if ((!track.empty() && run.track != track) || run.estimator != estimator || (faults && run.faults != *faults)) continue;
    odom.push_back(run.odom_rmse_m);
    est.push_back(run.est_rmse_m);
    diff.push_back(run.difference_pct);
    ++r.runs;
    if (run.est_rmse_m < run.odom_rmse_m) ++r.better_than_odometry;
    r.accepted += run.closures_accepted;
    r.rejected += run.closures_rejected;
    r.false_accepted += run.closures_false;
    r.beyond_strict += run.closures_beyond_strict;
    // fmax ignores the NaN of a run without closures.
    r.max_closure_error_m = std::fmax(r.max_closure_error_m, run.closure_errors.max_m);
    r.max_closure_error_deg = std::fmax(r.max_closure_error_deg, run.closure_errors.max_deg);
    r.merges += run.merges;
    r.merges_false += run.merges_false;
    r.merges_beyond_strict += run.merges_beyond_strict;
    r.max_merge_error_m = std::fmax(r.max_merge_error_m, run.merge_errors.max_m);
    r.max_merge_error_deg = std::fmax(r.max_merge_error_deg, run.merge_errors.max_deg);
  }
  r.mean_odom_rmse_m = Mean(odom);
  r.mean_est_rmse_m = Mean(est);
  r.mean_difference_pct = Mean(diff);
  return r;
}

}  // namespace wb
