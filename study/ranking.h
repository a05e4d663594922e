#pragma once

// Thesis ranking (Appendices 10-13, 16-21): per track, configurations ordered
// by difference to odometry (best = place 1; ties keep the plan's order), then
// by average place over the tracks, ties broken by average difference.
// Several seeds of a cell are averaged.
//
// With two seeds or more, each configuration is compared with the one ranked
// just above it by a paired Student's t test over the seeds: a seed's value of
// a configuration is its average difference over the tracks, the two
// configurations ran on the same recordings of that seed, so the per-seed
// differences d_s = this - above cancel what the seed's recording shares; their
// mean with the 95 % interval mean +- t(0.975, n - 1) s_d / sqrt(n)
// (MeanAndInterval, seed_statistics.h). An interval that contains 0 says the
// two are not distinguishable with these seeds; the place alone does not.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "study/seed_statistics.h"
#include "study/study_plan.h"
#include "study/study_record.h"

namespace wb {

// Which difference of a run ranks: the final loop's (Appendices 10-11, 16-21)
// or the centralized one (Appendices 12-13).
enum class RankingKey { kDifference, kCentralizedDifference };

// The run's value of `key`, in percent.
double RankingValue(const StudyRunRecord& run, RankingKey key);

// A configuration against the one ranked just above it, paired over the seeds.
struct VersusAbove {
  enum class Verdict { kNotDistinguishable, kBetter, kWorse };
  // Over the seeds both ran: this configuration's average difference over the
  // tracks minus the one above's (percentage points; positive: this is better).
  MeanWithInterval difference_pct;
  // Not distinguishable when the 95 % interval contains 0.
  Verdict verdict = Verdict::kNotDistinguishable;
};

struct RankedConfiguration {
  std::string configuration;
  std::map<std::string, double> difference_pct;  // per track, mean over seeds
  std::map<std::string, int> place;              // per track
  double average_difference_pct = 0.0;
  double average_place = 0.0;
  // Every configuration but the first, when at least 2 seeds ran on every track for both.
  std::optional<VersusAbove> versus_above;
};
// Over the runs of `estimator`, best first.
std::vector<RankedConfiguration> RankConfigurations(const StudyPlan& plan, const std::vector<StudyRunRecord>& runs,
                                                    const std::string& estimator, RankingKey key);

// "not distinguishable", "better" or "worse", as study.json and the report say it.
std::string VerdictName(VersusAbove::Verdict verdict);

// study.json's "ranking".
nlohmann::json ToJson(const std::vector<RankedConfiguration>& ranked);

}  // namespace wb
