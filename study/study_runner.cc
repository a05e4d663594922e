#include "study/study_runner.h"

#include <fstream>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/file_util.h"
#include "common/parallel_for.h"
#include "replay/replay_run.h"
#include "study/ranking.h"
#include "study/study_pictures.h"
#include "study/study_record.h"
#include "study/study_report.h"

namespace wb {

namespace {

// What makes a replay's result reusable: the same recording, replay options
// and build of the program (any rebuild replays again).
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

// The result.json of a completed replay with this key; cell.json is written
// only after every output of the run, so a killed study replays that cell again.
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

// The replay options of one cell: the study's, with the cell's configuration,
// estimator and injected faults.
ReplayOptions CellReplayOptions(const StudyOptions& options, const StudyPlan& plan, const StudyCell& cell) {
  ReplayOptions replay = options.replay;
  replay.configuration = cell.configuration;
  replay.estimator = cell.estimator;
  if (cell.estimator == "odometry") replay.estimator_parameters = nlohmann::json::object();
  replay.faults = plan.fault_cases[cell.fault_case].replay_faults;
  return replay;
}

// Replays every cell in parallel; each record lands in its cell's slot.
std::vector<StudyRunRecord> ReplayCells(const StudyOptions& options, const StudyPlan& plan,
                                        const std::map<DatasetKey, std::string>& dataset_paths,
                                        const std::map<DatasetKey, std::string>& dataset_sha256,
                                        const std::function<void(int, int, int)>& on_progress) {
  const std::string phase_dir = options.output_dir + "/" + StudyPhaseName(plan.phase);
  const std::vector<StudyCell> cells = StudyCells(plan);
  std::vector<StudyRunRecord> results(cells.size());
  std::mutex mutex;
  int done = 0, reused = 0;
  internal::ParallelFor(cells.size(), options.jobs, [&](size_t i) {
    const StudyCell& cell = cells[i];
    const ReplayOptions replay = CellReplayOptions(options, plan, cell);
    const DatasetKey key = CellDataset(plan, cell);
    const std::string run_dir = phase_dir + "/" + RunFolder(cell);
    const nlohmann::json cell_key = CellKey(replay, dataset_sha256.at(key));
    bool cached = false;
    const std::optional<nlohmann::json> previous =
        options.reuse_results ? CachedResult(run_dir, cell_key) : std::nullopt;
    if (previous) {
      results[i] = StudyRunRecordOfResult(cell, plan.loops, *previous);
      cached = true;
    } else {
      const ReplayResult result = RunReplay(dataset_paths.at(key), replay, run_dir);
      results[i] = StudyRunRecordOfResult(cell, plan.loops, ToJson(result.run));
      WriteFileAtomically(run_dir + "/cell.json", cell_key.dump(2) + "\n");
    }
    std::lock_guard<std::mutex> lock(mutex);
    ++done;
    reused += cached;
    if (on_progress) on_progress(done, static_cast<int>(cells.size()), reused);
  });
  return results;
}

}  // namespace

StudyResult RunStudy(const StudyOptions& options, const StudyPlan& plan,
                     const std::map<DatasetKey, std::string>& dataset_paths,
                     const std::function<void(int, int, int)>& on_progress) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("study: " + why);
  const std::string phase_dir = options.output_dir + "/" + StudyPhaseName(plan.phase);
  for (const DatasetKey& key : plan.datasets) {
    if (!dataset_paths.count(key)) throw std::invalid_argument("no dataset recorded for " + DatasetFileName(key));
  }
  StudyResult result;
  for (const DatasetKey& key : plan.datasets) result.dataset_sha256[key] = Sha256OfFile(dataset_paths.at(key));
  MakeDirectories(phase_dir + "/runs");
  for (const std::string& t : plan.tracks) MakeDirectories(phase_dir + "/runs/" + t);

  // Results land in their cell's slot, so study.json is the same whatever the number of jobs.
  result.runs = ReplayCells(options, plan, dataset_paths, result.dataset_sha256, on_progress);
  if (plan.phase == StudyPhase::kPhase1 || plan.phase == StudyPhase::kPhase2) {
    result.ranking = RankConfigurations(plan, result.runs, plan.ranking_estimator, RankingKey::kDifference);
  }
  WriteFileAtomically(phase_dir + "/study.json", StudyJson(options, plan, result).dump(2) + "\n");
  if (options.render) RenderPictures(plan, result, phase_dir);
  WriteFileAtomically(phase_dir + "/report.md", ReportMarkdown(plan, result, options.render));
  return result;
}

}  // namespace wb
