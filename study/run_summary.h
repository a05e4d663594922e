#pragma once

// Means over a study's runs, for the report and the command's table.

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "study/study_record.h"

namespace wb {

// Mean of the values; 0 for none.
double Mean(const std::vector<double>& values);

// Over the runs of one track (every track for "") and estimator (and fault case, when given):
// final-loop RMSE of odometry and estimate, difference, how many runs beat
// odometry, and their loop closures.
struct RunSummary {
  int runs = 0;
  int better_than_odometry = 0;
  double mean_odom_rmse_m = 0.0;
  double mean_est_rmse_m = 0.0;
  double mean_difference_pct = 0.0;
  int accepted = 0, rejected = 0, false_accepted = 0;
  int beyond_strict = 0;  // accepted closures more than 5 cm or 1 deg off
  // The largest error of an accepted closure over the runs; NaN without one.
  double max_closure_error_m = std::nan("");
  double max_closure_error_deg = std::nan("");
  int merges = 0, merges_false = 0, merges_beyond_strict = 0;  // revisits merged, checked like closures
  double max_merge_error_m = std::nan("");
  double max_merge_error_deg = std::nan("");
};
RunSummary SummariseRuns(const std::vector<StudyRunRecord>& runs, const std::string& track,
                         const std::string& estimator, const std::optional<std::string>& faults = std::nullopt);

}  // namespace wb
