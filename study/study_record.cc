#include "study/study_record.h"

#include <limits>

#include "replay/metrics.h"

namespace wb {

namespace {

// JSON has no NaN: result.json writes it as null.
double Number(const nlohmann::json& value) {
  return value.is_null() ? std::numeric_limits<double>::quiet_NaN() : value.get<double>();
}

StudyLoopRecord LoopRecordOfResult(const nlohmann::json& loop) {
  StudyLoopRecord r;
  r.loop = loop["loop"].get<int>();
  r.odom_rmse_m = Number(loop["odometry"]["rmse_m"]);
  r.est_rmse_m = Number(loop["estimate"]["rmse_m"]);
  r.odom_centralized_rmse_m = Number(loop["odometry"]["centralized_rmse_m"]);
  r.est_centralized_rmse_m = Number(loop["estimate"]["centralized_rmse_m"]);
  r.difference_pct = Number(loop["difference_pct"]);
  return r;
}

nlohmann::json ToJson(const StudyLoopRecord& loop) {
  return {{"loop", loop.loop},
          {"odom_rmse_m", loop.odom_rmse_m},
          {"est_rmse_m", loop.est_rmse_m},
          {"odom_centralized_rmse_m", loop.odom_centralized_rmse_m},
          {"est_centralized_rmse_m", loop.est_centralized_rmse_m},
          {"difference_pct", loop.difference_pct}};
}

ClosureErrorDistribution ClosureErrorsOfResult(const nlohmann::json& error) {
  ClosureErrorDistribution d;
  d.median_m = Number(error["median_m"]);
  d.p95_m = Number(error["p95_m"]);
  d.max_m = Number(error["max_m"]);
  d.median_deg = Number(error["median_deg"]);
  d.p95_deg = Number(error["p95_deg"]);
  d.max_deg = Number(error["max_deg"]);
  return d;
}

nlohmann::json ToJson(const ClosureErrorDistribution& d) {
  return {{"median_m", d.median_m}, {"p95_m", d.p95_m},         {"max_m", d.max_m},
          {"median_deg", d.median_deg}, {"p95_deg", d.p95_deg}, {"max_deg", d.max_deg}};
}

}  // namespace

StudyRunRecord StudyRunRecordOfResult(const StudyCell& cell, int loops, const nlohmann::json& result) {
  StudyRunRecord r;
  r.track = cell.track;
  r.faults = cell.fault_name;
  for (const nlohmann::json& w : result["sensor_faults"]["per_whisker"]) r.whiskers_declared_faulty += !w["declared"].empty();
  r.config = cell.configuration;
  r.estimator = cell.estimator;
  r.seed = cell.seed;
  r.loops = loops;
  for (const nlohmann::json& loop : result["per_loop"]) r.per_loop.push_back(LoopRecordOfResult(loop));
  const StudyLoopRecord& last = r.per_loop.back();
  r.odom_rmse_m = last.odom_rmse_m;
  r.est_rmse_m = last.est_rmse_m;
  r.difference_pct = last.difference_pct;
  r.odom_centralized_rmse_m = last.odom_centralized_rmse_m;
  r.est_centralized_rmse_m = last.est_centralized_rmse_m;
  r.centralized_difference_pct = ImprovementOverOdometryPercent(last.odom_centralized_rmse_m, last.est_centralized_rmse_m);
  r.closures_accepted = result["loop_closures"]["accepted"].get<int>();
  r.closures_rejected = result["loop_closures"]["rejected"].get<int>();
  r.closures_false = result["loop_closures"]["false"].get<int>();
  r.closures_beyond_strict = result["loop_closures"]["beyond_strict"].get<int>();
  r.closure_errors = ClosureErrorsOfResult(result["loop_closures"]["error"]);
  r.merges = result["revisit_merges"]["accepted"].get<int>();
  r.merges_false = result["revisit_merges"]["false"].get<int>();
  r.merges_beyond_strict = result["revisit_merges"]["beyond_strict"].get<int>();
  r.merge_errors = ClosureErrorsOfResult(result["revisit_merges"]["error"]);
  r.tip_error_median_m = Number(result["tip_error"]["median_m"]);
  r.map_points = result["map_points"].get<size_t>();
  r.dataset_sha256 = result["dataset"]["sha256"].get<std::string>();
  r.run_dir = RunFolder(cell);
  return r;
}

nlohmann::json ToJson(const StudyRunRecord& run) {
  nlohmann::json per_loop = nlohmann::json::array();
  for (const StudyLoopRecord& loop : run.per_loop) per_loop.push_back(ToJson(loop));
  return {{"track", run.track},
          {"faults", run.faults},
          {"whiskers_declared_faulty", run.whiskers_declared_faulty},
          {"config", run.config},
          {"estimator", run.estimator},
          {"seed", run.seed},
          {"loops", run.loops},
          {"odom_rmse_m", run.odom_rmse_m},
          {"est_rmse_m", run.est_rmse_m},
          {"difference_pct", run.difference_pct},
          {"odom_centralized_rmse_m", run.odom_centralized_rmse_m},
          {"est_centralized_rmse_m", run.est_centralized_rmse_m},
          {"centralized_difference_pct", run.centralized_difference_pct},
          {"per_loop", per_loop},
          {"loop_closures",
           {{"accepted", run.closures_accepted},
            {"rejected", run.closures_rejected},
            {"false", run.closures_false},
            {"beyond_strict", run.closures_beyond_strict},
            {"error", ToJson(run.closure_errors)}}},
          {"revisit_merges",
           {{"merged", run.merges},
            {"false", run.merges_false},
            {"beyond_strict", run.merges_beyond_strict},
            {"error", ToJson(run.merge_errors)}}},
          {"tip_error_median_m", run.tip_error_median_m},
          {"map_points", run.map_points},
          {"dataset_sha256", run.dataset_sha256},
          {"run_dir", run.run_dir}};
}

}  // namespace wb
