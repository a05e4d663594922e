#pragma once

// Running a planned study (study_plan.h). Outputs under <output_dir>/<phase>/:
// study.json (study_result.h), report.md, snapshots/<track>.png and
// charts/<track>.png (pictures of the featured configuration: S2 where it
// runs, else the best ranked), and
// runs/<track>/<config>_<estimator>_seed<seed>/ with each replay's outputs.
//
// Simulation is not done here (replay/ never sees the simulator): the caller
// records the datasets that PlanStudy lists and passes their paths.

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "study/dataset_key.h"
#include "study/study_options.h"
#include "study/study_plan.h"
#include "study/study_result.h"

namespace wb {

// Replays every cell of the plan, or of its shard (StudyOptions::shard; the
// datasets its cells replay must be recorded, one path per key), writes
// study.json and report.md, and returns what they hold. A shard writes
// shards/shard-K-of-N.json instead (study_merge.h joins the shards) and
// returns its own runs, without a ranking.
// A cell whose run folder holds a complete result of the same recording,
// options and program build is reused, so a killed study continues where it
// stopped. With StudyOptions::regression_gate, the result's regressions
// compare its cells with the baseline's (regression_gate.h; the baseline is
// read before any replay), and study.json and report.md show them.
// on_progress(done, total, reused) is called after each cell, from one thread
// at a time. Throws std::invalid_argument for options that are not
// valid (StudyOptions::IsValid) or a dataset of the plan without a path.
StudyResult RunStudy(const StudyOptions& options, const StudyPlan& plan,
                     const std::map<DatasetKey, std::string>& dataset_paths,
                     const std::function<void(int, int, int)>& on_progress = {});

// The recordings a shard's cells replay, in the plan's order: the ones it must simulate.
std::vector<DatasetKey> ShardDatasets(const StudyPlan& plan, const StudyShard& shard);

// study.json, the pictures and report.md of a whole study in
// <output_dir>/<phase>/, with the ranking of phases 1 and 2 and the
// statistics over the seeds filled in.
void WriteStudyOutputs(const StudyOptions& options, const StudyPlan& plan, StudyResult& result);

}  // namespace wb
