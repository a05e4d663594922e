// whiskerbench merge OUT SHARD_DIR...: the shards of a study (study --shard
// K/N) joined into the study an unsharded run writes (study/study_merge.h).

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "apps/commands.h"
#include "study/study_merge.h"

namespace wb {

void AddMergeCommand(CLI::App& app) {
  struct MergeArgs {
    std::string output_dir;
    std::vector<std::string> shard_dirs;
  };
  auto args = std::make_shared<MergeArgs>();
  CLI::App* cmd = app.add_subcommand(
      "merge", "Join the shards of a study (study --shard K/N) into its study.json, report and pictures: the same as "
               "an unsharded run's");
  cmd->add_option("output", args->output_dir, "Study folder to write <phase>/study.json, report.md and runs/ into")
      ->required();
  cmd->add_option("shard_dirs", args->shard_dirs,
                  "The folders the shards ran with (study -o), each holding <phase>/shards/shard-K-of-N.json; one "
                  "folder may hold several shards")
      ->required();
  cmd->callback([args] {
    const MergedStudy merged = MergeStudy(args->output_dir, args->shard_dirs);
    const std::string phase_dir = args->output_dir + "/" + StudyPhaseName(merged.plan.phase);
    std::printf("merged       %d shards, %zu replays\n", merged.shards, merged.result.runs.size());
    std::printf("report       %s/report.md\nresults      %s/study.json\n", phase_dir.c_str(), phase_dir.c_str());
  });
}

}  // namespace wb
