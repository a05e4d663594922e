#include "replay/run_result.h"

namespace wb {
namespace {

nlohmann::json DatasetJson(const DatasetProvenance& d) {
  return {{"path", d.path},   {"sha256", d.sha256},   {"seed", d.seed},
          {"track", d.track}, {"loops", d.loops},     {"library", d.library},
          {"sensor_rate_hz", d.sensor_rate_hz}};
}

nlohmann::json PerLoopJson(const std::vector<LoopScore>& per_loop) {
  nlohmann::json loops;
  for (size_t k = 0; k < per_loop.size(); ++k) {
    const LoopScore& s = per_loop[k];
    loops.push_back({{"loop", k + 1},
                     {"end_s", s.odometry.end_stamp_s},
                     {"odometry", ToJson(s.odometry.up_to_loop_end)},
                     {"estimate", ToJson(s.estimate.up_to_loop_end)},
                     {"odometry_loop_only", ToJson(s.odometry.loop_only)},
                     {"estimate_loop_only", ToJson(s.estimate.loop_only)},
                     {"difference_pct", s.difference_pct}});
  }
  return loops;
}

nlohmann::json LoopClosuresJson(const LoopClosureScores& c) {
  nlohmann::json each = nlohmann::json::array();
  for (const LoopClosureScore& s : c.each) {
    each.push_back({{"from_s", s.from_s},
                    {"to_s", s.to_s},
                    {"error_m", s.error_m},
                    {"error_deg", s.error_deg},
                    {"false", s.is_false}});
  }
  const ClosureErrorDistribution& e = c.errors;
  return {{"accepted", c.accepted},
          {"rejected", c.rejected},
          {"false", c.false_accepted},
          {"beyond_strict", c.beyond_strict},
          {"each", each},
          {"error",
           {{"median_m", e.median_m}, {"p95_m", e.p95_m}, {"max_m", e.max_m},
            {"median_deg", e.median_deg}, {"p95_deg", e.p95_deg}, {"max_deg", e.max_deg}}},
          {"false_if_beyond",
           {{"translation_m", c.false_beyond_translation_m},
            {"rotation_deg", c.false_beyond_rotation_deg}}},
          {"strict_if_beyond",
           {{"translation_m", c.strict_beyond_translation_m},
            {"rotation_deg", c.strict_beyond_rotation_deg}}}};
}

nlohmann::json SensorFaultsJson(const SensorFaultReport& r) {
  nlohmann::json injected = nlohmann::json::array();
  for (const SensorFault& f : r.injected) {
    injected.push_back({{"kind", SensorFaultKindName(f.kind)},
                        {f.kind == SensorFaultKind::kArrayLost ? "array" : "whisker", f.target},
                        {"start_s", f.start_s}});
  }
  nlohmann::json detected = nlohmann::json::array();
  for (const WhiskerHealth& w : r.per_whisker) {
    nlohmann::json declarations = nlohmann::json::array();
    for (const SensorHealthMonitor::Declaration& d : w.declared) {
      declarations.push_back({{"kind", d.kind}, {"stamp_s", static_cast<double>(d.stamp_ns) * 1e-9}});
    }
    detected.push_back(
        {{"whisker", w.whisker}, {"declared", declarations}, {"excluded_readings", w.excluded_readings}});
  }
  return {{"injected", injected},
          {"dropped_frame_fraction", r.dropped_frame_fraction},
          {"dropped_frames", r.dropped_frames},
          {"detection", r.detection},
          {"per_whisker", detected},
          {"excluded_readings", r.excluded_readings}};
}

nlohmann::json BagJson(const BagReplayReport& b) {
  return {{"topics",
           {{"whiskers", b.whiskers_topic},
            {"odometry", b.odometry_topic},
            {"imu", b.imu_topic},
            {"truth", b.truth_topic.empty() ? nlohmann::json(nullptr) : nlohmann::json(b.truth_topic)}}},
          {"units", b.units},
          {"representation", b.representation},
          {"whisker_messages", b.whisker_messages},
          {"scans_outside_coverage", b.scans_outside_coverage},
          {"unavailable_readings", b.unavailable_readings},
          {"unzeroed_whiskers", b.unzeroed_whiskers}};
}

}  // namespace

nlohmann::json ToJson(const ThesisErrors& e) {
  return {{"rmse_m", e.rmse_m}, {"centralized_rmse_m", e.centralized_rmse_m}, {"count", e.count}};
}

nlohmann::json ToJson(const ErrorStatistics& s) {
  return {{"rmse_m", s.rmse_m}, {"mean_m", s.mean_m}, {"median_m", s.median_m}, {"std_m", s.std_m},
          {"min_m", s.min_m},   {"max_m", s.max_m},   {"count", s.count}};
}

nlohmann::json ToJson(const RunResult& result) {
  nlohmann::json j;
  j["whiskerbench_version"] = result.whiskerbench_version;
  j["dataset"] = DatasetJson(result.dataset);
  j["configuration"] = result.configuration;
  j["enabled_whiskers"] = result.enabled_whiskers;
  j["estimator"] = result.estimator;
  j["estimator_parameters"] = result.estimator_parameters;
  j["estimator_overrides"] = result.estimator_overrides;
  j["build_id"] = result.build_id;
  j["parameters"] = {{"map_voxel_size_m", result.parameters.map_voxel_size_m},
                     {"zeroing_frames", result.parameters.zeroing_frames},
                     {"contact_threshold_sigmas", result.parameters.contact_threshold_sigmas}};
  j["frames"] = result.frames;
  if (result.bag) j["rm3_bag"] = BagJson(*result.bag);
  if (!result.scored) {
    j["loop_closures"] = {{"accepted", result.loop_closures.accepted}, {"rejected", result.loop_closures.rejected}};
    j["estimator_statistics"] = result.estimator_statistics;
    j["sensor_faults"] = SensorFaultsJson(result.sensor_faults);
    j["map_points"] = result.map_points;
    return j;
  }
  j["per_loop"] = PerLoopJson(result.per_loop);
  j["odom_rmse_m"] = result.per_loop.back().odometry.up_to_loop_end.rmse_m;
  j["est_rmse_m"] = result.per_loop.back().estimate.up_to_loop_end.rmse_m;
  j["difference_pct"] = result.per_loop.back().difference_pct;
  j["ape"] = {{"odometry", ToJson(result.ape.odometry)},
              {"estimate", ToJson(result.ape.estimate)},
              {"estimate_se2_aligned", ToJson(result.ape.estimate_se2_aligned)}};
  j["rpe"] = {{"odometry", ToJson(result.rpe.odometry)},
              {"estimate", ToJson(result.rpe.estimate)}};
  j["loop_closures"] = LoopClosuresJson(result.loop_closures);
  j["revisit_merges"] = LoopClosuresJson(result.revisit_merges);
  j["revisit_merges"].erase("rejected");  // a merge is decided, not a candidate that can be rejected
  j["estimator_statistics"] = result.estimator_statistics;
  j["sensor_faults"] = SensorFaultsJson(result.sensor_faults);
  j["tip_error"] = ToJson(result.tip_error);
  j["map_points"] = result.map_points;
  return j;
}

}  // namespace wb
