#include "study/study_merge.h"

#include <filesystem>
#include <map>
#include <optional>
#include <stdexcept>

#include "common/file_util.h"
#include "study/cell_cache.h"
#include "study/study_runner.h"
#include "study/study_shard.h"

namespace wb {
namespace {

namespace fs = std::filesystem;

struct Shard {
  std::string manifest_path;
  std::string phase_dir;  // the folder its runs are relative to
  StudyShard shard;
  nlohmann::json manifest;
};

[[noreturn]] void Refuse(const std::string& why) { throw std::invalid_argument("merge: " + why); }

// The shard manifests of one folder: <dir>/<phase>/shards/shard-*-of-*.json.
std::vector<Shard> ReadShards(const std::string& dir) {
  std::vector<Shard> shards;
  std::error_code error;
  for (const fs::directory_entry& phase : fs::directory_iterator(dir, error)) {
    const fs::path shards_dir = phase.path() / "shards";
    if (!fs::is_directory(shards_dir)) continue;
    for (const fs::directory_entry& file : fs::directory_iterator(shards_dir)) {
      const std::string name = file.path().filename().string();
      if (name.rfind("shard-", 0) != 0 || file.path().extension() != ".json") continue;
      Shard s{file.path().string(), phase.path().string(), {}, {}};
      try {
        s.manifest = nlohmann::json::parse(ReadFileToString(s.manifest_path));
        s.shard.index = s.manifest.at("shard").get<int>();
        s.shard.count = s.manifest.at("of").get<int>();
        s.manifest.at("plan").at("phase").get<std::string>();
        s.manifest.at("runs").get<std::vector<std::string>>();
        s.manifest.at("datasets").get<std::map<std::string, std::string>>();
      } catch (const nlohmann::json::exception& e) {
        Refuse("'" + s.manifest_path + "' is not a complete shard manifest (" + e.what() + ")");
      }
      if (!s.shard.IsValid(nullptr)) Refuse("'" + s.manifest_path + "' names no valid shard K of N");
      shards.push_back(std::move(s));
    }
  }
  if (error) Refuse("cannot read the folder '" + dir + "': " + error.message());
  if (shards.empty()) {
    Refuse("'" + dir + "' holds no shard of a study: expected " + dir +
           "/<phase>/shards/shard-K-of-N.json, written by study --shard K/N");
  }
  return shards;
}

std::string Name(const StudyShard& shard) {
  return "shard " + std::to_string(shard.index) + " of " + std::to_string(shard.count);
}

// The N shards of one study, each once, in order.
std::vector<Shard> OneStudy(std::vector<Shard> found) {
  const Shard first = found.front();  // a copy: the shards move into their slots
  std::vector<std::optional<Shard>> by_index(static_cast<size_t>(first.shard.count));
  for (Shard& s : found) {
    if (s.shard.count != first.shard.count || s.manifest["plan"] != first.manifest["plan"] ||
        s.manifest["build_id"] != first.manifest["build_id"]) {
      Refuse("'" + s.manifest_path + "' is of another study than '" + first.manifest_path +
             "' (another plan, shard count or build)");
    }
    std::optional<Shard>& slot = by_index[static_cast<size_t>(s.shard.index - 1)];
    if (slot) Refuse(Name(s.shard) + " is given twice: '" + slot->manifest_path + "' and '" + s.manifest_path + "'");
    slot = std::move(s);
  }
  std::vector<Shard> shards;
  for (size_t i = 0; i < by_index.size(); ++i) {
    if (!by_index[i]) Refuse(Name({static_cast<int>(i) + 1, first.shard.count}) + " is missing");
    shards.push_back(std::move(*by_index[i]));
  }
  return shards;
}

// Every run of every shard, checked complete and made by this build with the
// study's options; in study order.
std::vector<StudyRunRecord> CollectRuns(const StudyOptions& options, const StudyPlan& plan,
                                        const std::vector<Shard>& shards, StudyResult* result) {
  const std::vector<StudyCell> cells = StudyCells(plan);
  std::vector<StudyRunRecord> runs;
  for (const Shard& s : shards) {
    const auto [first, last] = ShardCellRange(cells.size(), s.shard);
    const std::vector<std::string> listed = s.manifest["runs"].get<std::vector<std::string>>();
    if (s.manifest.value("first_cell", size_t{0}) != first || listed.size() != last - first) {
      Refuse("'" + s.manifest_path + "' lists " + std::to_string(listed.size()) + " runs; " + Name(s.shard) +
             " of this study has " + std::to_string(last - first));
    }
    const std::map<std::string, std::string> shas = s.manifest["datasets"].get<std::map<std::string, std::string>>();
    for (size_t i = first; i < last; ++i) {
      const DatasetKey key = CellDataset(plan, cells[i]);
      const auto sha = shas.find(DatasetFileName(key));
      if (sha == shas.end()) Refuse("'" + s.manifest_path + "' has no recording " + DatasetFileName(key));
      result->dataset_sha256[key] = sha->second;
      const std::string run_dir = s.phase_dir + "/" + RunFolder(cells[i]);
      const std::optional<nlohmann::json> run =
          CachedResult(run_dir, CellKey(CellReplayOptions(options, plan, cells[i]), sha->second));
      if (!run) {
        Refuse("the run '" + run_dir + "' of " + Name(s.shard) +
               " is missing or incomplete, or not of this build and study (its cell.json and result.json)");
      }
      runs.push_back(StudyRunRecordOfResult(cells[i], plan.loops, *run));
    }
  }
  return runs;
}

// The shards' run folders into the merged phase folder, where it is another one.
void CopyRuns(const std::vector<Shard>& shards, const StudyPlan& plan, const std::string& phase_dir) {
  const std::vector<StudyCell> cells = StudyCells(plan);
  for (const Shard& s : shards) {
    std::error_code same_error;
    if (fs::exists(phase_dir) && fs::equivalent(s.phase_dir, phase_dir, same_error)) continue;
    const auto [first, last] = ShardCellRange(cells.size(), s.shard);
    for (size_t i = first; i < last; ++i) {
      const fs::path to = fs::path(phase_dir) / RunFolder(cells[i]);
      fs::create_directories(to);
      fs::copy(fs::path(s.phase_dir) / RunFolder(cells[i]), to,
               fs::copy_options::recursive | fs::copy_options::overwrite_existing);
    }
  }
}

}  // namespace

MergedStudy MergeStudy(const std::string& output_dir, const std::vector<std::string>& shard_dirs) {
  if (shard_dirs.empty()) Refuse("no shard folder given");
  std::vector<Shard> found;
  for (const std::string& dir : shard_dirs) {
    for (Shard& s : ReadShards(dir)) found.push_back(std::move(s));
  }
  const std::vector<Shard> shards = OneStudy(std::move(found));
  const nlohmann::json& inputs = shards.front().manifest["plan"];
  const StudyOptions options = StudyOptionsOfPlanInputs(inputs, output_dir);
  MergedStudy merged{PlanStudy(options), {}, static_cast<int>(shards.size())};
  StudyPlan& plan = merged.plan;
  plan.configurations_source = inputs.at("configurations_source").get<std::string>();
  StudyResult& result = merged.result;
  result.runs = CollectRuns(options, plan, shards, &result);
  CopyRuns(shards, plan, output_dir + "/" + StudyPhaseName(plan.phase));
  WriteStudyOutputs(options, plan, result);
  return merged;
}

}  // namespace wb
