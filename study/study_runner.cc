#include "study/study_runner.h"

#include <mutex>
#include <optional>
#include <set>
#include <stdexcept>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/file_util.h"
#include "common/parallel_for.h"
#include "replay/replay_run.h"
#include "study/cell_cache.h"
#include "study/decoded_recordings.h"
#include "study/ranking.h"
#include "study/regression_gate.h"
#include "study/study_pictures.h"
#include "study/study_record.h"
#include "study/study_report.h"

namespace wb {

namespace {

// The units the plan's configurations enable, together: what a shared
// decoding of a recording decodes.
WhiskerMask PlanUnits(const StudyPlan& plan) {
  WhiskerMask units;
  for (const std::string& c : plan.configurations) units |= ParseWhiskerConfiguration(c);
  return units;
}

// One cell to replay, with what it needs.
struct PendingCell {
  size_t index = 0;  // into the study's cells
  ReplayOptions replay;
  DecodedRecordings::Key recording;
  std::string run_dir;
  nlohmann::json key;  // CellKey
};

// Replays the cells [first, last) in parallel; each record lands in its cell's
// slot. Cells with a complete result of this build in their folder are reused.
std::vector<StudyRunRecord> ReplayCells(const StudyOptions& options, const StudyPlan& plan,
                                        const std::pair<size_t, size_t>& range,
                                        const std::map<DatasetKey, std::string>& dataset_paths,
                                        const std::map<DatasetKey, std::string>& dataset_sha256,
                                        const std::function<void(int, int, int)>& on_progress) {
  const std::string phase_dir = options.output_dir + "/" + StudyPhaseName(plan.phase);
  const std::vector<StudyCell> cells = StudyCells(plan);
  const int total = static_cast<int>(range.second - range.first);
  std::vector<StudyRunRecord> results(range.second - range.first);  // cell i in slot i - range.first
  std::vector<PendingCell> pending;
  std::map<DecodedRecordings::Key, int> uses;
  int done = 0, reused = 0;
  for (size_t i = range.first; i < range.second; ++i) {
    PendingCell p{i, CellReplayOptions(options, plan, cells[i]), {CellDataset(plan, cells[i]), cells[i].fault_case},
                  phase_dir + "/" + RunFolder(cells[i]), {}};
    p.key = CellKey(p.replay, dataset_sha256.at(p.recording.first));
    // An external program may have changed since its cell ran, and the bench cannot tell: it always runs again.
    const bool reusable = options.reuse_results && !IsExternalEstimator(cells[i].estimator);
    const std::optional<nlohmann::json> previous = reusable ? CachedResult(p.run_dir, p.key) : std::nullopt;
    if (previous) {
      results[i - range.first] = StudyRunRecordOfResult(cells[i], plan.loops, *previous);
      ++done;
      ++reused;
      continue;
    }
    ++uses[p.recording];
    pending.push_back(std::move(p));
  }
  if (on_progress && reused > 0) on_progress(done, total, reused);
  const WhiskerMask units = PlanUnits(plan);
  DecodedRecordings decoded(uses, [&](const DecodedRecordings::Key& key) {
    return DecodeRecording(dataset_paths.at(key.first), dataset_sha256.at(key.first), units,
                           FaultCaseReplayOptions(options, plan, key.second));
  });
  std::mutex mutex;
  internal::ParallelFor(pending.size(), options.jobs, [&](size_t j) {
    const PendingCell& p = pending[j];
    const ReplayResult result = options.decode_once
                                    ? RunReplay(*decoded.Acquire(p.recording), p.replay, p.run_dir)
                                    : RunReplay(dataset_paths.at(p.recording.first), p.replay, p.run_dir);
    if (options.decode_once) decoded.Release(p.recording);
    results[p.index - range.first] = StudyRunRecordOfResult(cells[p.index], plan.loops, ToJson(result.run));
    WriteFileAtomically(p.run_dir + "/cell.json", p.key.dump(2) + "\n");
    std::lock_guard<std::mutex> lock(mutex);
    ++done;
    if (on_progress) on_progress(done, total, reused);
  });
  return results;
}

// What shard K of N did, for merge (study_merge.h).
void WriteShardManifest(const StudyOptions& options, const StudyPlan& plan, const std::pair<size_t, size_t>& range,
                        const StudyResult& result, const std::string& phase_dir) {
  nlohmann::json datasets = nlohmann::json::object();
  for (const auto& [key, sha256] : result.dataset_sha256) datasets[DatasetFileName(key)] = sha256;
  nlohmann::json runs = nlohmann::json::array();
  for (const StudyRunRecord& run : result.runs) runs.push_back(run.run_dir);
  const nlohmann::json manifest = {{"shard", options.shard.index},      {"of", options.shard.count},
                                   {"first_cell", range.first},         {"cells", range.second - range.first},
                                   {"plan", StudyPlanInputs(options, plan)}, {"datasets", datasets},
                                   {"runs", runs},                     {"build_id", ProgramBuildId()}};
  MakeDirectories(phase_dir + "/shards");
  WriteFileAtomically(phase_dir + "/" + ShardManifestPath(options.shard), manifest.dump(2) + "\n");
}

// The datasets the cells [first, last) replay, in the plan's order.
std::vector<DatasetKey> CellDatasets(const StudyPlan& plan, const std::pair<size_t, size_t>& range) {
  const std::vector<StudyCell> cells = StudyCells(plan);
  std::set<DatasetKey> used;
  for (size_t i = range.first; i < range.second; ++i) used.insert(CellDataset(plan, cells[i]));
  std::vector<DatasetKey> keys;
  for (const DatasetKey& key : plan.datasets) {
    if (used.count(key)) keys.push_back(key);
  }
  return keys;
}

}  // namespace

std::vector<DatasetKey> ShardDatasets(const StudyPlan& plan, const StudyShard& shard) {
  return CellDatasets(plan, ShardCellRange(StudyCells(plan).size(), shard));
}

void WriteStudyOutputs(const StudyOptions& options, const StudyPlan& plan, StudyResult& result) {
  const std::string phase_dir = options.output_dir + "/" + StudyPhaseName(plan.phase);
  if (plan.phase == StudyPhase::kPhase1 || plan.phase == StudyPhase::kPhase2) {
    result.ranking = RankConfigurations(plan, result.runs, plan.ranking_estimator, RankingKey::kDifference);
  }
  result.seed_statistics = StatisticsOverSeeds(plan, result.runs);
  WriteFileAtomically(phase_dir + "/study.json", StudyJson(options, plan, result).dump(2) + "\n");
  if (options.render) RenderPictures(plan, result, phase_dir);
  WriteFileAtomically(phase_dir + "/report.md", ReportMarkdown(plan, result, options.render));
}

StudyResult RunStudy(const StudyOptions& options, const StudyPlan& plan,
                     const std::map<DatasetKey, std::string>& dataset_paths,
                     const std::function<void(int, int, int)>& on_progress) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("study: " + why);
  const std::string phase_dir = options.output_dir + "/" + StudyPhaseName(plan.phase);
  const std::pair<size_t, size_t> range = ShardCellRange(StudyCells(plan).size(), options.shard);
  // Read before any replay, so a bad baseline fails early (and may be the study.json this run rewrites).
  const std::vector<StudyRunRecord> baseline = options.regression_gate.enabled()
                                                   ? ReadBaselineRuns(options.regression_gate.baseline_path)
                                                   : std::vector<StudyRunRecord>{};
  StudyResult result;
  for (const DatasetKey& key : CellDatasets(plan, range)) {
    if (!dataset_paths.count(key)) throw std::invalid_argument("no dataset recorded for " + DatasetFileName(key));
    result.dataset_sha256[key] = Sha256OfFile(dataset_paths.at(key));
  }
  MakeDirectories(phase_dir + "/runs");
  for (const std::string& t : plan.tracks) MakeDirectories(phase_dir + "/runs/" + t);

  // Results land in their cell's slot, so study.json is the same whatever the number of jobs.
  result.runs = ReplayCells(options, plan, range, dataset_paths, result.dataset_sha256, on_progress);
  if (options.shard.whole()) {
    if (options.regression_gate.enabled()) {
      result.regressions = CompareWithBaseline(baseline, result.runs, options.regression_gate);
    }
    WriteStudyOutputs(options, plan, result);
  } else {
    WriteShardManifest(options, plan, range, result, phase_dir);
  }
  return result;
}

}  // namespace wb
