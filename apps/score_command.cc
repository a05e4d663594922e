// whiskerbench score GROUNDTRUTH.tum ESTIMATE.tum: two TUM trajectories from
// anywhere scored with the replay's metrics (replay/trajectory_score.h).

#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "apps/commands.h"
#include "common/file_util.h"
#include "replay/trajectory_score.h"

namespace wb {

namespace {

struct ScoreArgs {
  std::string ground_truth;
  std::string estimate;
  std::string alignment = "none";
  std::string json;
  TrajectoryScoreOptions options;
};

void PrintLoopRow(const std::string& name, double end_s, const ThesisErrors& up_to, const ThesisErrors& only) {
  std::printf("%-10s %10.3f %12.6f %14.6f %12.6f %14.6f %8zu\n", name.c_str(), end_s, up_to.rmse_m,
              up_to.centralized_rmse_m, only.rmse_m, only.centralized_rmse_m, only.count);
}

void PrintStatisticsRow(const std::string& name, const ErrorStatistics& s) {
  std::printf("%-16s %10.6f %10.6f %10.6f %10.6f %10.6f %10.6f %8zu\n", name.c_str(), s.rmse_m, s.mean_m, s.median_m,
              s.std_m, s.min_m, s.max_m, s.count);
}

void PrintScore(const ScoreArgs& args, const TrajectoryScore& score) {
  std::printf("ground truth %s: %zu poses\n", args.ground_truth.c_str(), score.reference_poses);
  std::printf("estimate     %s: %zu poses, %zu associated within %g s\n", args.estimate.c_str(), score.estimate_poses,
              score.associated_poses, score.options.association.max_time_difference_s);
  std::printf("\nthesis eq. 1: xy RMSE from the start to the end of each loop, then over the loop alone [m]\n");
  std::printf("%-10s %10s %12s %14s %12s %14s %8s\n", "loop", "end_s", "rmse_m", "centralized_m", "loop_rmse_m",
              "loop_central_m", "poses");
  for (size_t k = 0; k < score.per_loop.size(); ++k) {
    const LoopErrors& loop = score.per_loop[k];
    PrintLoopRow(std::to_string(k + 1), loop.end_stamp_s, loop.up_to_loop_end, loop.loop_only);
  }
  std::printf("%-10s %10s %12.6f %14.6f %12s %14s %8zu\n", "whole run", "", score.whole_run.rmse_m,
              score.whole_run.centralized_rmse_m, "", "", score.whole_run.count);
  std::printf("\nevo, translation [m]\n%-16s %10s %10s %10s %10s %10s %10s %8s\n", "metric", "rmse_m", "mean_m",
              "median_m", "std_m", "min_m", "max_m", "count");
  PrintStatisticsRow("APE (" + ApeAlignmentName(score.options.ape) + ")", score.ape.stats);
  PrintStatisticsRow("RPE (" + std::to_string(score.options.rpe.delta_frames) + " frame)", score.rpe.stats);
}

void RunScoreCommand(ScoreArgs& args) {
  args.options.ape = ParseApeAlignment(args.alignment);
  const Trajectory ground_truth = ReadTum(args.ground_truth);
  const Trajectory estimate = ReadTum(args.estimate);
  TrajectoryScore score;
  try {
    score = ScoreTrajectories(ground_truth, estimate, args.options);
  } catch (const std::exception& e) {
    throw std::runtime_error("score: '" + args.estimate + "' against '" + args.ground_truth + "': " + e.what());
  }
  PrintScore(args, score);
  if (!args.json.empty()) {
    WriteFileAtomically(args.json, ToJson(score).dump(2) + "\n");
    std::printf("\njson         %s\n", args.json.c_str());
  }
}

}  // namespace

void AddScoreCommand(CLI::App& app) {
  auto args = std::make_shared<ScoreArgs>();
  CLI::App* cmd = app.add_subcommand(
      "score", "Score an estimated trajectory against ground truth (TUM files from anywhere) with the replay's "
               "metrics: thesis eq. 1 per loop and over the run, centralized RMSE, evo APE and RPE");
  cmd->add_option("groundtruth", args->ground_truth, "Ground truth, TUM ('stamp tx ty tz qx qy qz qw' lines)")
      ->required();
  cmd->add_option("estimate", args->estimate, "Estimate, TUM, on the ground truth's time base")->required();
  cmd->add_option("--loop-ends", args->options.loop_ends_s,
                  "Ground-truth stamps where the loops end, increasing, e.g. 74.5,147.0 (a replay's result.json "
                  "per_loop[].end_s, to 9 decimals as its TUM files hold them); default: the whole run only")
      ->delimiter(',');
  cmd->add_option("--align", args->alignment,
                  "Alignment of the estimate for the APE: none, se2 (planar), se3 (evo -a) or sim3 (evo -as); "
                  "eq. 1 and the RPE are never aligned")
      ->capture_default_str();
  cmd->add_option("--t-max-diff", args->options.association.max_time_difference_s,
                  "Largest stamp difference of an associated pose pair in seconds (evo --t_max_diff)")
      ->capture_default_str();
  cmd->add_option("--t-offset", args->options.association.estimate_time_offset_s,
                  "Seconds added to the estimate's stamps before associating (evo --t_offset)")
      ->capture_default_str();
  cmd->add_option("--delta", args->options.rpe.delta_frames, "RPE pose distance in frames (evo --delta)")
      ->capture_default_str();
  cmd->add_option("--json", args->json, "Also write every figure to this JSON file");
  cmd->callback([args] { RunScoreCommand(*args); });
}

}  // namespace wb
