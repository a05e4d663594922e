#include "study/ranking.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "study/run_summary.h"

namespace wb {

namespace {

// `key` of the runs of one track, configuration and estimator (of one seed, when given).
std::vector<double> ValuesOf(const std::vector<StudyRunRecord>& runs, const std::string& track,
                             const std::string& config, const std::string& estimator, RankingKey key,
                             std::optional<uint64_t> seed = std::nullopt) {
  std::vector<double> values;
  for (const StudyRunRecord& run : runs) {
    if (run.track == track && run.config == config && run.estimator == estimator && (!seed || run.seed == *seed)) {
      values.push_back(RankingValue(run, key));
    }
  }
  return values;
}

// Per track, the mean over seeds of `key` of the configuration's runs.
RankedConfiguration Differences(const StudyPlan& plan, const std::vector<StudyRunRecord>& runs,
                                const std::string& config, const std::string& estimator, RankingKey key) {
  RankedConfiguration r;
  r.configuration = config;
  for (const std::string& track : plan.tracks) {
    r.difference_pct[track] = Mean(ValuesOf(runs, track, config, estimator, key));
  }
  return r;
}

// Per seed of the plan, the configuration's average of `key` over the tracks;
// NaN for a seed that did not run on every track.
std::vector<double> PerSeedAverages(const StudyPlan& plan, const std::vector<StudyRunRecord>& runs,
                                    const std::string& config, const std::string& estimator, RankingKey key) {
  std::vector<double> averages;
  for (uint64_t seed : plan.seeds) {
    double sum = 0.0;
    bool every_track = true;
    for (const std::string& track : plan.tracks) {
      const std::vector<double> values = ValuesOf(runs, track, config, estimator, key, seed);
      every_track = every_track && !values.empty();
      sum += Mean(values);
    }
    averages.push_back(every_track ? sum / static_cast<double>(plan.tracks.size())
                                   : std::numeric_limits<double>::quiet_NaN());
  }
  return averages;
}

// Paired over the seeds both have (ranking.h); none for fewer than two.
std::optional<VersusAbove> Versus(const std::vector<double>& mine, const std::vector<double>& above) {
  std::vector<double> paired;
  for (size_t i = 0; i < mine.size(); ++i) {
    if (!std::isnan(mine[i]) && !std::isnan(above[i])) paired.push_back(mine[i] - above[i]);
  }
  if (paired.size() < 2) return std::nullopt;
  VersusAbove v;
  v.difference_pct = MeanAndInterval(paired);
  if (v.difference_pct.ci95_low > 0.0) v.verdict = VersusAbove::Verdict::kBetter;
  if (v.difference_pct.ci95_high < 0.0) v.verdict = VersusAbove::Verdict::kWorse;
  return v;
}

}  // namespace

double RankingValue(const StudyRunRecord& run, RankingKey key) {
  switch (key) {
    case RankingKey::kDifference: return run.difference_pct;
    case RankingKey::kCentralizedDifference: return run.centralized_difference_pct;
  }
  throw std::logic_error("unknown ranking key");
}

std::vector<RankedConfiguration> RankConfigurations(const StudyPlan& plan, const std::vector<StudyRunRecord>& runs,
                                                    const std::string& estimator, RankingKey key) {
  std::vector<RankedConfiguration> ranked;
  for (const std::string& config : plan.configurations) ranked.push_back(Differences(plan, runs, config, estimator, key));
  for (const std::string& track : plan.tracks) {
    std::vector<size_t> order(ranked.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
      return ranked[a].difference_pct[track] > ranked[b].difference_pct[track];
    });
    for (size_t p = 0; p < order.size(); ++p) ranked[order[p]].place[track] = static_cast<int>(p) + 1;
  }
  for (RankedConfiguration& r : ranked) {
    double pct = 0.0, place = 0.0;
    for (const std::string& track : plan.tracks) {
      pct += r.difference_pct[track];
      place += r.place[track];
    }
    r.average_difference_pct = pct / static_cast<double>(plan.tracks.size());
    r.average_place = place / static_cast<double>(plan.tracks.size());
  }
  std::stable_sort(ranked.begin(), ranked.end(), [](const RankedConfiguration& a, const RankedConfiguration& b) {
    if (a.average_place != b.average_place) return a.average_place < b.average_place;
    return a.average_difference_pct > b.average_difference_pct;
  });
  for (size_t i = 1; i < ranked.size(); ++i) {
    ranked[i].versus_above = Versus(PerSeedAverages(plan, runs, ranked[i].configuration, estimator, key),
                                    PerSeedAverages(plan, runs, ranked[i - 1].configuration, estimator, key));
  }
  return ranked;
}

std::string VerdictName(VersusAbove::Verdict verdict) {
  switch (verdict) {
    case VersusAbove::Verdict::kNotDistinguishable: return "not distinguishable";
    case VersusAbove::Verdict::kBetter: return "better";
    case VersusAbove::Verdict::kWorse: return "worse";
  }
  throw std::logic_error("unknown verdict");
}

nlohmann::json ToJson(const std::vector<RankedConfiguration>& ranked) {
  nlohmann::json out = nlohmann::json::array();
  for (const RankedConfiguration& r : ranked) {
    nlohmann::json one = {{"config", r.configuration},
                          {"difference_pct", r.difference_pct},
                          {"place", r.place},
                          {"average_difference_pct", r.average_difference_pct},
                          {"average_place", r.average_place}};
    if (r.versus_above) {
      const MeanWithInterval& d = r.versus_above->difference_pct;
      one["versus_above"] = {{"seeds", d.n},
                             {"mean_difference_pct", d.mean},
                             {"stddev_difference_pct", d.stddev},
                             {"ci95_difference_pct", {d.ci95_low, d.ci95_high}},
                             {"verdict", VerdictName(r.versus_above->verdict)}};
    }
    out.push_back(std::move(one));
  }
  return out;
}

}  // namespace wb
