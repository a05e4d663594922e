#include "study/heldout_study.h"

#include <sstream>
#include <stdexcept>

#include "common/file_util.h"
#include "replay/run_scoring.h"
#include "study/report_format.h"
#include "study/run_summary.h"
#include "study/seed_roles.h"
#include "whiskerbench/version.h"

namespace wb {
namespace {

void Refuse(const std::string& rule) { throw std::invalid_argument("study --phase heldout: " + rule); }

// Every seed a test seed: the split that makes the figures held out.
void RequireTestSeeds(const std::vector<uint64_t>& seeds) {
  for (uint64_t seed : seeds) {
    if (RoleOf(seed) != SeedRole::kTest) {
      Refuse("runs test seeds (" + std::to_string(kFirstTestSeed) + " and above), got " + std::to_string(seed) +
             " (development seeds " + std::to_string(kFirstDevelopmentSeed) + "-" +
             std::to_string(kLastDevelopmentSeed) + " are for choosing parameters)");
    }
  }
}

// The tracks of a stage, then "" for all of them together.
std::vector<std::string> TracksAndAll(const StudyPlan& plan) {
  std::vector<std::string> tracks = plan.tracks;
  tracks.push_back("");
  return tracks;
}

// One row of a stage's summary: a track ("" = all) and estimator, its runs and its statistics over the seeds.
struct HeldoutRow {
  std::string track;
  std::string estimator;
  RunSummary runs;
  const SeedStatistics* over_seeds = nullptr;  // in the stage's result; null where there is none
};

// Every (track, estimator) of the stage, tracks then all, in the plan's order.
std::vector<HeldoutRow> RowsOf(const HeldoutStage& stage) {
  std::vector<HeldoutRow> rows;
  for (const std::string& track : TracksAndAll(stage.plan)) {
    for (const std::string& e : stage.plan.estimators) {
      rows.push_back({track, e, SummariseRuns(stage.result.runs, track, e),
                      FindTrackStatistics(stage.result.seed_statistics, track, e)});
    }
  }
  return rows;
}

nlohmann::json RowJson(const HeldoutRow& row) {
  const RunSummary& runs = row.runs;
  nlohmann::json json = {{"track", row.track.empty() ? "all" : row.track},
                         {"estimator", row.estimator},
                         {"mean_odom_rmse_m", runs.mean_odom_rmse_m},
                         {"mean_est_rmse_m", runs.mean_est_rmse_m},
                         {"closures_accepted", runs.accepted},
                         {"closures_false", runs.false_accepted},
                         {"closures_beyond_strict", runs.beyond_strict},
                         {"revisits_merged", runs.merges},
                         {"merges_false", runs.merges_false},
                         {"merges_beyond_strict", runs.merges_beyond_strict}};
  if (row.over_seeds != nullptr) json["over_seeds"] = ToJson(*row.over_seeds);
  return json;
}

void StageTable(std::ostringstream& md, const HeldoutStage& stage) {
  const StudyPlan& plan = stage.plan;
  md << "\n## " << StudyPhaseName(plan.phase) << ": " << JoinNames(plan.configurations) << ", " << plan.loops
     << " loops, " << plan.seeds.size() << " seeds (" << StudyPhaseName(plan.phase) << "/report.md)\n\n"
     << "| track | estimator | mean odometry RMSE [m] | mean estimate RMSE [m] | difference, mean [%] | 95 % "
        "interval [%] | worst seed [%] | (cell, seed) pairs better than odometry | loop closures accepted / false / "
        "beyond 5 cm or 1° | revisits merged / false / beyond 5 cm or 1° |\n|---|---|---|---|---|---|---|---|---|---|\n";
  for (const HeldoutRow& row : RowsOf(stage)) {
    if (row.estimator == "odometry" || row.over_seeds == nullptr) continue;
    const RunSummary& r = row.runs;
    const SeedStatistics& s = *row.over_seeds;
    const MeanWithInterval& d = s.difference_pct;
    md << "| " << (row.track.empty() ? "**all**" : row.track) << " | " << row.estimator << " | "
       << Fixed(r.mean_odom_rmse_m, 3) << " | " << Fixed(r.mean_est_rmse_m, 3) << " | " << Pct(d.mean) << " | "
       << Pct(d.ci95_low) << " to " << Pct(d.ci95_high) << " | " << Pct(s.worst_difference_pct) << " (seed "
       << s.worst_seed << ") | " << s.runs_better_than_odometry << " of " << s.runs << " | " << r.accepted << " / "
       << r.false_accepted << " / " << r.beyond_strict << " | " << r.merges << " / " << r.merges_false << " / "
       << r.merges_beyond_strict << " |\n";
  }
}

std::string Overrides(const StudyOptions& given) {
  const nlohmann::json& overrides = given.replay.estimator_parameters;
  return overrides.empty() ? "none (every parameter as committed)" : "`" + overrides.dump() + "`";
}

}  // namespace

std::vector<StudyOptions> HeldoutStudies(const StudyOptions& given) {
  if (!given.shard.whole()) Refuse("runs whole studies; run --phase 1 and --phase final with --shard and merge them");
  if (given.regression_gate.enabled()) Refuse("has no regression gate: no --baseline");
  if (given.track_seed == 0) Refuse("draws the random track anew: --track-seed 0 is the development layout");
  StudyOptions phase1 = given;
  phase1.phase = StudyPhase::kPhase1;
  if (phase1.seeds.empty()) {
    for (int i = 0; i < kHeldoutSeeds; ++i) phase1.seeds.push_back(given.seed + static_cast<uint64_t>(i));
  }
  RequireTestSeeds(phase1.seeds);
  StudyOptions final_test = phase1;
  final_test.phase = StudyPhase::kFinal;
  final_test.configurations = {kHeldoutFinalConfiguration};
  return {phase1, final_test};
}

nlohmann::json HeldoutSummaryJson(const StudyOptions& given, const std::vector<HeldoutStage>& stages) {
  nlohmann::json summary = {{"whiskerbench_version", WHISKERBENCH_VERSION},
                            {"estimator_parameter_overrides", given.replay.estimator_parameters},
                            {"stages", nlohmann::json::array()}};
  for (const HeldoutStage& stage : stages) {
    nlohmann::json s = {{"phase", StudyPhaseName(stage.plan.phase)},
                        {"seeds", stage.plan.seeds},
                        {"seed_roles", SeedRolesOf(stage.plan.seeds)},
                        {"configurations", stage.plan.configurations},
                        {"loops", stage.plan.loops},
                        {"track_seed", stage.plan.track_seed},
                        {"rows", nlohmann::json::array()}};
    for (const HeldoutRow& row : RowsOf(stage)) s["rows"].push_back(RowJson(row));
    summary["stages"].push_back(std::move(s));
  }
  return summary;
}

std::string HeldoutSummaryMarkdown(const StudyOptions& given, const std::vector<HeldoutStage>& stages) {
  std::ostringstream md;
  md << "# whiskerbench held-out test\n\nwhiskerbench " << WHISKERBENCH_VERSION << "; test seeds";
  for (uint64_t s : stages.front().plan.seeds) md << " " << s;
  md << "; estimator parameter overrides: " << Overrides(given) << "; the final test's random track has layout "
     << stages.back().plan.track_seed << " (the development layout is 0).\n\n"
     << "Difference = (odometry RMSE - estimate RMSE) / odometry RMSE at the end of the final loop; a seed's value "
        "is the mean over the configurations, and the interval is the 95 % Student's t interval of the mean over "
        "the seeds. A closure is false beyond "
     << Significant(kFalseLoopTranslation_m) << " m or " << Significant(kFalseLoopRotation_deg) << "°.\n";
  for (const HeldoutStage& stage : stages) StageTable(md, stage);
  return md.str();
}

void WriteHeldoutSummary(const StudyOptions& given, const std::vector<HeldoutStage>& stages) {
  const std::string dir = given.output_dir + "/heldout";
  MakeDirectories(dir);
  WriteFileAtomically(dir + "/summary.json", HeldoutSummaryJson(given, stages).dump(2) + "\n");
  WriteFileAtomically(dir + "/summary.md", HeldoutSummaryMarkdown(given, stages));
}

}  // namespace wb
