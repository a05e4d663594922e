#pragma once

// Thesis ranking (Appendices 10-13, 16-21): per track, configurations ordered
// by difference to odometry (best = place 1; ties keep the plan's order), then
// by average place over the tracks, ties broken by average difference.
// Several seeds of a cell are averaged.

#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "study/study_plan.h"
#include "study/study_record.h"

namespace wb {

// Which difference of a run ranks: the final loop's (Appendices 10-11, 16-21)
// or the centralized one (Appendices 12-13).
enum class RankingKey { kDifference, kCentralizedDifference };

// The run's value of `key`, in percent.
double RankingValue(const StudyRunRecord& run, RankingKey key);

struct RankedConfiguration {
  std::string configuration;
  std::map<std::string, double> difference_pct;  // per track, mean over seeds
  std::map<std::string, int> place;              // per track
  double average_difference_pct = 0.0;
  double average_place = 0.0;
};
// Over the runs of `estimator`, best first.
std::vector<RankedConfiguration> RankConfigurations(const StudyPlan& plan, const std::vector<StudyRunRecord>& runs,
                                                    const std::string& estimator, RankingKey key);

// study.json's "ranking".
nlohmann::json ToJson(const std::vector<RankedConfiguration>& ranked);

}  // namespace wb
