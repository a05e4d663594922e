#pragma once

// The record of one replay of a study, as study.json's "runs" hold it: the
// errors at the end of every loop and of the final one, the loop closures and
// where the run's files are. Built from the replay's result.json (a fresh
// replay's or one reused from its run folder), so that both give the same record.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "replay/run_result.h"
#include "study/study_plan.h"

namespace wb {

// RMSE over the run up to the end of one loop (thesis section 4.1.1).
struct StudyLoopRecord {
  int loop = 0;  // 1 for the first
  double odom_rmse_m = 0.0;
  double est_rmse_m = 0.0;
  double odom_centralized_rmse_m = 0.0;
  double est_centralized_rmse_m = 0.0;
  double difference_pct = 0.0;  // of est_rmse_m to odom_rmse_m; positive is better than odometry
};

struct StudyRunRecord {
  std::string track;
  std::string faults = "none";  // the fault case's name
  int whiskers_declared_faulty = 0;  // by the health monitor, whatever the kind
  std::string config;
  std::string estimator;
  uint64_t seed = 0;
  int loops = 0;
  // Of the final loop.
  double odom_rmse_m = 0.0;
  double est_rmse_m = 0.0;
  double difference_pct = 0.0;
  double odom_centralized_rmse_m = 0.0;
  double est_centralized_rmse_m = 0.0;
  double centralized_difference_pct = 0.0;
  std::vector<StudyLoopRecord> per_loop;
  int closures_accepted = 0;
  int closures_rejected = 0;
  int closures_false = 0;  // accepted, but beyond the replay's tolerance of the truth
  int closures_beyond_strict = 0;  // accepted, and off by more than 5 cm or 1 deg (run_scoring.h)
  ClosureErrorDistribution closure_errors;  // of the accepted ones against ground truth
  // Revisits merged into an earlier pass, checked against ground truth like the closures.
  int merges = 0;
  int merges_false = 0;
  int merges_beyond_strict = 0;
  ClosureErrorDistribution merge_errors;
  double tip_error_median_m = 0.0;  // NaN (null in JSON) where no tip was in contact
  size_t map_points = 0;
  std::string dataset_sha256;
  std::string run_dir;  // RunFolder, relative to the phase's folder
};

// The record of a cell's replay from its result.json content.
StudyRunRecord StudyRunRecordOfResult(const StudyCell& cell, int loops, const nlohmann::json& result);

// One entry of study.json's "runs".
nlohmann::json ToJson(const StudyRunRecord& run);

}  // namespace wb
