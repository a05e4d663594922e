#include <cstdio>
#include <memory>

#include "apps/commands.h"
#include "apps/json_argument.h"
#include "replay/replay_run.h"

namespace wb {

namespace {

struct ReplayArgs {
  std::string dataset;
  std::string estimator_parameters;
  std::string output_dir;
  ReplayOptions options;
  bool quiet = false;
};

void RunReplayCommand(ReplayArgs& args) {
  if (!args.estimator_parameters.empty()) {
    args.options.estimator_parameters = ReadJsonObjectArgument(args.estimator_parameters, "--slam-params");
  }
  const ReplayResult result = RunReplay(args.dataset, args.options, args.output_dir, [&](double fraction) {
    if (args.quiet) return;
    std::fprintf(stderr, "\rreplaying %s: %5.1f %%", args.options.configuration.c_str(), 100.0 * fraction);
    std::fflush(stderr);
  });
  if (!args.quiet) std::fprintf(stderr, "\n");
  std::printf("run          %s (configuration %s, estimator %s)\n", args.output_dir.c_str(),
              args.options.configuration.c_str(), args.options.estimator.c_str());
  std::printf("%-6s %12s %12s %10s %14s %14s\n", "loop", "odom_rmse_m", "est_rmse_m", "diff_pct", "odom_central_m",
              "est_central_m");
  for (size_t k = 0; k < result.odometry_per_loop.size(); ++k) {
    const ThesisErrors& o = result.odometry_per_loop[k].up_to_loop_end;
    const ThesisErrors& e = result.estimate_per_loop[k].up_to_loop_end;
    std::printf("%-6zu %12.3f %12.3f %10.1f %14.3f %14.3f\n", k + 1, o.rmse_m, e.rmse_m,
                ImprovementOverOdometryPercent(o.rmse_m, e.rmse_m), o.centralized_rmse_m, e.centralized_rmse_m);
  }
  std::printf("tips         median %.2f mm, max %.2f mm from the true tips over %zu contacts\n",
              result.tip_error.median_m * 1e3, result.tip_error.max_m * 1e3, result.tip_error.count);
  std::printf("map          %zu points in map.pcd\n", result.map_points);
}

}  // namespace

void AddReplayCommand(CLI::App& app) {
  auto args = std::make_shared<ReplayArgs>();
  CLI::App* cmd = app.add_subcommand(
      "replay", "Replay a dataset for one whisker configuration and estimator; write trajectories, map and metrics");
  cmd->add_option("dataset", args->dataset, "Dataset written by 'whiskerbench simulate' (.mcap)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("-o,--output", args->output_dir, "Run folder for groundtruth/odom/estimate.tum, map.pcd, "
                                                   "result.json, summary.md")
      ->required();
  cmd->add_option("--config", args->options.configuration, "Whisker configuration: N1..N8, S1..S8, custom:<list>")
      ->capture_default_str();
  cmd->add_option("--slam", args->options.estimator, "Estimator: odometry, thesis or core")
      ->capture_default_str();
  cmd->add_option("--slam-params", args->estimator_parameters,
                  "Overrides of the estimator's parameters: a JSON object, inline or in a file");
  cmd->add_option("--voxel", args->options.map_voxel_size_m, "Map voxel size in metres")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_flag("-q,--quiet", args->quiet, "No progress output");
  cmd->callback([args] { RunReplayCommand(*args); });
}

}  // namespace wb
