#include "study/ranking.h"

#include <algorithm>
#include <stdexcept>

#include "study/run_summary.h"

namespace wb {

namespace {

// Per track, the mean over seeds of `key` of the configuration's runs.
RankedConfiguration Differences(const StudyPlan& plan, const std::vector<StudyRunRecord>& runs,
                                const std::string& config, const std::string& estimator, RankingKey key) {
  RankedConfiguration r;
  r.configuration = config;
  for (const std::string& track : plan.tracks) {
    std::vector<double> values;
    for (const StudyRunRecord& run : runs) {
      if (run.track == track && run.config == config && run.estimator == estimator) {
        values.push_back(RankingValue(run, key));
      }
    }
    r.difference_pct[track] = Mean(values);
  }
  return r;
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
  return ranked;
}

nlohmann::json ToJson(const std::vector<RankedConfiguration>& ranked) {
  nlohmann::json out = nlohmann::json::array();
  for (const RankedConfiguration& r : ranked) {
    out.push_back({{"config", r.configuration},
                   {"difference_pct", r.difference_pct},
                   {"place", r.place},
                   {"average_difference_pct", r.average_difference_pct},
                   {"average_place", r.average_place}});
  }
  return out;
}

}  // namespace wb
