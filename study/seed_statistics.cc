#include "study/seed_statistics.h"

#include <boost/math/distributions/students_t.hpp>

#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>

namespace wb {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The statistics of the runs `in_group` selects, a seed's value being their mean.
// Appends nothing for a group without runs.
// The group a statistic is of: track, configuration, estimator, fault case ("" = every one).
struct GroupKey {
  std::string track, config, estimator, faults;
};

void AddGroup(const StudyPlan& plan, const std::vector<StudyRunRecord>& runs,
              const std::function<bool(const StudyRunRecord&)>& in_group, const GroupKey& key,
              std::vector<SeedStatistics>* all) {
  SeedStatistics s;
  s.track = key.track;
  s.config = key.config;
  s.estimator = key.estimator;
  s.faults = key.faults;
  for (uint64_t seed : plan.seeds) {
    double sum = 0.0;
    int count = 0;
    for (const StudyRunRecord& r : runs) {
      if (r.seed != seed || !in_group(r)) continue;
      sum += r.difference_pct;
      ++count;
      ++s.runs;
      s.runs_better_than_odometry += r.difference_pct > 0.0;
    }
    if (count == 0) continue;
    const double value = sum / count;
    s.per_seed.push_back({seed, value});
    if (s.per_seed.size() == 1 || value < s.worst_difference_pct) {
      s.worst_difference_pct = value;
      s.worst_seed = seed;
    }
  }
  if (s.per_seed.empty()) return;
  std::vector<double> values;
  for (const SeedValue& v : s.per_seed) values.push_back(v.difference_pct);
  s.difference_pct = MeanAndInterval(values);
  all->push_back(std::move(s));
}

}  // namespace

MeanWithInterval MeanAndInterval(const std::vector<double>& values) {
  if (values.empty()) throw std::invalid_argument("MeanAndInterval: no values");
  MeanWithInterval m;
  m.n = static_cast<int>(values.size());
  for (double v : values) m.mean += v;
  m.mean /= m.n;
  if (m.n < 2) {
    m.stddev = m.ci95_low = m.ci95_high = kNaN;
    return m;
  }
  double squares = 0.0;
  for (double v : values) squares += (v - m.mean) * (v - m.mean);
  m.stddev = std::sqrt(squares / (m.n - 1));
  const double t = boost::math::quantile(boost::math::students_t(m.n - 1), 0.975);
  const double half_width = t * m.stddev / std::sqrt(static_cast<double>(m.n));
  m.ci95_low = m.mean - half_width;
  m.ci95_high = m.mean + half_width;
  return m;
}

std::vector<SeedStatistics> StatisticsOverSeeds(const StudyPlan& plan, const std::vector<StudyRunRecord>& runs) {
  std::vector<SeedStatistics> all;
  for (const FaultCase& fault_case : plan.fault_cases) {
    const std::string& f = fault_case.name;
    for (const std::string& t : plan.tracks) {
      for (const std::string& c : plan.configurations) {
        for (const std::string& e : plan.estimators) {
          AddGroup(
              plan, runs,
              [&](const StudyRunRecord& r) { return r.track == t && r.config == c && r.estimator == e && r.faults == f; },
              {t, c, e, f}, &all);
        }
      }
    }
    for (const std::string& t : plan.tracks) {
      for (const std::string& e : plan.estimators) {
        AddGroup(
            plan, runs, [&](const StudyRunRecord& r) { return r.track == t && r.estimator == e && r.faults == f; },
            {t, "", e, f}, &all);
      }
    }
    for (const std::string& e : plan.estimators) {
      AddGroup(plan, runs, [&](const StudyRunRecord& r) { return r.estimator == e && r.faults == f; },
               {"", "", e, f}, &all);
    }
  }
  return all;
}

const SeedStatistics* FindTrackStatistics(const std::vector<SeedStatistics>& all, const std::string& track,
                                          const std::string& estimator) {
  for (const SeedStatistics& s : all) {
    if (s.config.empty() && s.track == track && s.estimator == estimator && s.faults == "none") return &s;
  }
  return nullptr;
}

nlohmann::json ToJson(const SeedStatistics& s) {
  const MeanWithInterval& d = s.difference_pct;
  return {{"track", s.track},
          {"config", s.config},
          {"estimator", s.estimator},
          {"faults", s.faults},
          {"seeds", d.n},
          {"mean_difference_pct", d.mean},
          {"stddev_difference_pct", d.stddev},
          {"ci95_difference_pct", {d.ci95_low, d.ci95_high}},
          {"worst_seed", s.worst_seed},
          {"worst_difference_pct", s.worst_difference_pct},
          {"runs", s.runs},
          {"runs_better_than_odometry", s.runs_better_than_odometry}};
}

}  // namespace wb
