#include "study/cell_cache.h"

#include <fstream>

#include "common/file_util.h"

namespace wb {

ReplayOptions FaultCaseReplayOptions(const StudyOptions& options, const StudyPlan& plan, size_t fault_case) {
  ReplayOptions replay = options.replay;
  replay.faults = plan.fault_cases[fault_case].replay_faults;
  return replay;
}

ReplayOptions CellReplayOptions(const StudyOptions& options, const StudyPlan& plan, const StudyCell& cell) {
  ReplayOptions replay = FaultCaseReplayOptions(options, plan, cell.fault_case);
  replay.configuration = cell.configuration;
  replay.estimator = cell.estimator;
  if (cell.estimator == "odometry") replay.estimator_parameters = nlohmann::json::object();
  return replay;
}

nlohmann::json CellKey(const ReplayOptions& replay, const std::string& dataset_sha256) {
  nlohmann::json faults = nlohmann::json::array();
  for (const SensorFault& f : replay.faults.faults) {
    faults.push_back({SensorFaultKindName(f.kind), f.target, f.start_s, f.drift_per_s});
  }
  return {{"dataset_sha256", dataset_sha256},
          {"configuration", replay.configuration},
          {"estimator", replay.estimator},
          {"estimator_overrides", replay.estimator_parameters},
          {"map_voxel_size_m", replay.map_voxel_size_m},
          {"zeroing_frames", replay.zeroing_frames},
          {"contact_threshold_sigmas", replay.inverse.contact_threshold_sigmas},
          {"faults", faults},
          {"dropped_frame_fraction", replay.faults.dropped_frame_fraction},
          {"fault_seed", replay.faults.seed},
          {"detect_faults", replay.detect_faults},
          {"build_id", ProgramBuildId()}};
}

std::optional<nlohmann::json> CachedResult(const std::string& run_dir, const nlohmann::json& key) {
  std::ifstream cell(run_dir + "/cell.json");
  std::ifstream result(run_dir + "/result.json");
  if (!cell || !result) return std::nullopt;
  try {
    if (nlohmann::json::parse(cell) != key) return std::nullopt;
    return nlohmann::json::parse(result);
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;
  }
}

}  // namespace wb
