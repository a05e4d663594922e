#include <sys/resource.h>

#include <cstdio>
#include <memory>

#include "apps/commands.h"
#include "common/progress.h"
#include "apps/json_argument.h"
#include "replay/replay_run.h"
#include "robot_model/whisker_configurations.h"

namespace wb {

namespace {

struct ReplayArgs {
  std::string dataset;
  std::string estimator_parameters;
  std::string faults;
  int random_faults = 0;
  uint64_t fault_seed = 1;
  bool no_fault_detection = false;
  std::string output_dir;
  ReplayOptions options;
  bool quiet = false;
};

void RunReplayCommand(ReplayArgs& args) {
  if (!args.estimator_parameters.empty()) {
    args.options.estimator_parameters = ReadJsonObjectArgument(args.estimator_parameters, "--slam-params");
  }
  args.options.faults = ParseSensorFaultPlan(args.faults, args.fault_seed);
  if (args.random_faults > 0) {
    const std::vector<int> enabled = EnabledWhiskers(ParseWhiskerConfiguration(args.options.configuration));
    const SensorFaultPlan random = MakeRandomSensorFaultPlan(args.fault_seed, args.random_faults, enabled,
                                                             kRandomFaultEarliest_s, kRandomFaultLatest_s);
    args.options.faults.faults.insert(args.options.faults.faults.end(), random.faults.begin(), random.faults.end());
  }
  args.options.detect_faults = !args.no_fault_detection;
  ProgressLine progress("replaying " + args.options.configuration);
  const ReplayResult result = RunReplay(args.dataset, args.options, args.output_dir, [&](double fraction) {
    if (!args.quiet) progress.Update(fraction);
  });
  if (!args.quiet) progress.Finish();
  std::printf("run          %s (configuration %s, estimator %s)\n", args.output_dir.c_str(),
              args.options.configuration.c_str(), args.options.estimator.c_str());
  std::printf("%-6s %12s %12s %10s %14s %14s\n", "loop", "odom_rmse_m", "est_rmse_m", "diff_pct", "odom_central_m",
              "est_central_m");
  for (size_t k = 0; k < result.run.per_loop.size(); ++k) {
    const ThesisErrors& o = result.run.per_loop[k].odometry.up_to_loop_end;
    const ThesisErrors& e = result.run.per_loop[k].estimate.up_to_loop_end;
    std::printf("%-6zu %12.3f %12.3f %10.1f %14.3f %14.3f\n", k + 1, o.rmse_m, e.rmse_m,
                ImprovementOverOdometryPercent(o.rmse_m, e.rmse_m), o.centralized_rmse_m, e.centralized_rmse_m);
  }
  std::printf("tips         median %.2f mm, max %.2f mm from the true tips over %zu contacts\n",
              result.run.tip_error.median_m * 1e3, result.run.tip_error.max_m * 1e3, result.run.tip_error.count);
  std::printf("map          %zu points in map.pcd\n", result.run.map_points);
  struct rusage usage;
  ::getrusage(RUSAGE_SELF, &usage);
  std::printf("speed        estimator %.0f frames/s (%.2f s in Process for the whole run, one thread); peak "
              "memory of the replay %.0f MB\n",
              result.estimator_frames_per_s, result.estimator_seconds, usage.ru_maxrss / 1024.0);
  const SensorFaultReport& faults = result.run.sensor_faults;
  bool declared = false;
  for (const WhiskerHealth& w : faults.per_whisker) declared = declared || !w.declared.empty();
  if (!args.options.faults.empty() || declared) {
    std::printf("faults       %zu injected, %lld frame(s) dropped; declared:", args.options.faults.faults.size(),
                static_cast<long long>(faults.dropped_frames));
    for (const WhiskerHealth& w : faults.per_whisker) {
      for (const SensorHealthMonitor::Declaration& d : w.declared) {
        std::printf(" %d:%s@%.2fs", w.whisker, d.kind.c_str(), static_cast<double>(d.stamp_ns) * 1e-9);
      }
    }
    std::printf("%s\n", declared ? "" : " none");
  }
}

}  // namespace

void AddExecTimeoutOption(CLI::App* cmd, double* reply_timeout_s) {
  cmd->add_option("--exec-timeout", *reply_timeout_s,
                  "Seconds an external estimator may take to answer one line before it is stopped")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
}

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
  cmd->add_option("--slam", args->options.estimator,
                  "Estimator: odometry, thesis, core, or exec:COMMAND for a program that speaks the bench's line "
                  "protocol (docs/external_estimators.md)")
      ->capture_default_str();
  AddExecTimeoutOption(cmd, &args->options.exec_reply_timeout_s);
  cmd->add_option("--slam-params", args->estimator_parameters,
                  "Overrides of the estimator's parameters: a JSON object, inline or in a file");
  cmd->add_option("--voxel", args->options.map_voxel_size_m, "Map voxel size in metres")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--faults", args->faults,
                  "Sensor faults to inject: kind:target@start_s,... with kind frozen, zero, saturated, drift "
                  "(target: whisker) or array (target: array 0-7), and dropped:fraction of Hall frames");
  cmd->add_option("--random-faults", args->random_faults,
                  "Also inject this many whisker faults on distinct enabled whiskers, kinds cycling frozen, zero, "
                  "saturated, drift, starting at seeded times between 2.5 and 60 s")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--fault-seed", args->fault_seed, "Seed of the random faults and dropped frames")
      ->capture_default_str();
  cmd->add_flag("--no-fault-detection", args->no_fault_detection,
                "Use every reading, even from units the health monitor would exclude");
  cmd->add_flag("-q,--quiet", args->quiet, "No progress output");
  cmd->callback([args] { RunReplayCommand(*args); });
}

}  // namespace wb
