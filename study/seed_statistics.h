#pragma once

// A study's results over its seeds, the repeated trials of each cell: the
// mean difference to odometry with its 95 % confidence interval, the spread,
// the worst seed and how often the estimator beats odometry. The seeds are
// independent runs whose spread is not known beforehand, so the interval is
// Student's t: mean +- t(0.975, n - 1) s / sqrt(n) [student1908: sec. 1].

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "study/study_plan.h"
#include "study/study_record.h"

namespace wb {

struct MeanWithInterval {
  int n = 0;
  double mean = 0.0;
  double stddev = 0.0;     // sample standard deviation (n - 1); NaN for n < 2
  double ci95_low = 0.0;   // NaN for n < 2
  double ci95_high = 0.0;  // NaN for n < 2
};

// Throws std::invalid_argument for no values.
MeanWithInterval MeanAndInterval(const std::vector<double>& values);

// A group's value for one seed: the mean difference of its runs with that seed.
struct SeedValue {
  uint64_t seed = 0;
  double difference_pct = 0.0;
};

// Difference to odometry (final loop, %) of one group of runs over the seeds.
struct SeedStatistics {
  std::string track;          // "" over every track
  std::string config;         // "" over every configuration (the mean over them per seed)
  std::string estimator;
  std::string faults = "none";
  MeanWithInterval difference_pct;  // over the seeds
  std::vector<SeedValue> per_seed;  // what difference_pct is over, in the plan's order (the strip chart's dots)
  double worst_difference_pct = 0.0;
  uint64_t worst_seed = 0;
  int runs = 0;                       // (cell, seed) pairs
  int runs_better_than_odometry = 0;  // difference > 0
};

// Per cell (track, configuration, estimator, fault case); per track and
// estimator over the configurations; per estimator over everything: in that
// order, each in the plan's order. A group's value for a seed is the mean of
// its runs with that seed.
std::vector<SeedStatistics> StatisticsOverSeeds(const StudyPlan& plan, const std::vector<StudyRunRecord>& runs);

// The group over the configurations of one track ("" = every track) and
// estimator, without faults; null where there is none.
const SeedStatistics* FindTrackStatistics(const std::vector<SeedStatistics>& all, const std::string& track,
                                          const std::string& estimator);

nlohmann::json ToJson(const SeedStatistics& statistics);

}  // namespace wb
