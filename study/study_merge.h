#pragma once

// Joining the shards of a study (study --shard K/N, study_shard.h) into the
// study an unsharded run writes: the same study.json bytes, report and
// pictures. The shards may have run in one folder or in several (one per
// machine); their run folders are copied into the merged one.

#include <string>
#include <vector>

#include "study/study_plan.h"
#include "study/study_result.h"

namespace wb {

// Reads <dir>/<phase>/shards/shard-K-of-N.json of every given folder, checks
// that they are the N shards of one study made by this build with every run
// complete, then writes <output_dir>/<phase>/study.json, report.md and the
// pictures. Throws std::invalid_argument naming the folder or shard at fault,
// before writing anything, for a folder without shards, a shard missing,
// given twice or of another study, or a run folder that is missing or
// incomplete.
struct MergedStudy {
  StudyPlan plan;
  StudyResult result;
  int shards = 0;
};
MergedStudy MergeStudy(const std::string& output_dir, const std::vector<std::string>& shard_dirs);

}  // namespace wb
