#pragma once

// What a study found, and its study.json (one record per run, for other
// tools; the same bytes whatever the number of jobs).

#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "study/dataset_key.h"
#include "study/ranking.h"
#include "study/regression_gate.h"
#include "study/seed_statistics.h"
#include "study/study_options.h"
#include "study/study_plan.h"
#include "study/study_record.h"

namespace wb {

struct StudyResult {
  std::vector<StudyRunRecord> runs;                  // in StudyCells order
  std::map<DatasetKey, std::string> dataset_sha256;  // of every recording of the plan
  // Phases 1 and 2: by the ranking estimator's difference; empty otherwise.
  std::vector<RankedConfiguration> ranking;
  // Over the seeds, per cell, track and estimator (seed_statistics.h).
  std::vector<SeedStatistics> seed_statistics;
  // Against the baseline, when StudyOptions::regression_gate names one.
  std::optional<RegressionReport> regressions;
};

// The content of study.json.
nlohmann::json StudyJson(const StudyOptions& options, const StudyPlan& plan, const StudyResult& result);

}  // namespace wb
