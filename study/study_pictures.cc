#include "study/study_pictures.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <vector>

#include "common/file_util.h"
#include "golden/chart.h"
#include "golden/png_io.h"
#include "golden/strip_chart.h"
#include "replay/run_snapshot.h"
#include "study/thesis_reference.h"

namespace wb {

namespace {

// Of the estimators but odometry, in the plan's order, in both charts.
const Rgb8 kPalette[] = {{0, 114, 189}, {217, 83, 25}, {119, 172, 48}, {126, 47, 142}};
const Rgb8 kOdometryChartRgb{kOdometryRgb[0], kOdometryRgb[1], kOdometryRgb[2]};

// The k-th estimator but odometry's colour, the same in both charts.
Rgb8 EstimatorRgb(size_t k) { return kPalette[k % std::size(kPalette)]; }

const StudyRunRecord* FindRun(const std::vector<StudyRunRecord>& runs, const std::string& track,
                              const std::string& config, const std::string& estimator, uint64_t seed) {
  for (const StudyRunRecord& run : runs) {
    if (run.track == track && run.config == config && run.estimator == estimator && run.seed == seed &&
        run.faults == "none") {
      return &run;
    }
  }
  return nullptr;
}

// The featured run's odometry, every SLAM estimator's estimate and, in the
// final test of S2, the thesis's Table 4.
std::vector<ChartSeries> LoopErrorSeries(const StudyPlan& plan, const StudyResult& result, const std::string& track,
                                         const std::string& config, const StudyRunRecord& featured) {
  const uint64_t seed = plan.seeds.front();
  std::vector<ChartSeries> series(1);
  series[0].label = "odometry";
  series[0].rgb = kOdometryChartRgb;
  for (const StudyLoopRecord& loop : featured.per_loop) series[0].rmse_m.push_back(loop.odom_rmse_m);
  size_t colour = 0;
  for (const std::string& e : plan.estimators) {
    if (e == "odometry") continue;
    const StudyRunRecord* run = FindRun(result.runs, track, config, e, seed);
    ChartSeries s;
    s.label = e;
    s.rgb = EstimatorRgb(colour++);
    for (const StudyLoopRecord& loop : run->per_loop) s.rmse_m.push_back(loop.est_rmse_m);
    series.push_back(s);
  }
  const nlohmann::json& table4 = ThesisResults()["table4_final_S2_5_loops"];
  if (plan.phase == StudyPhase::kFinal && config == kThesisFinalConfiguration && table4.contains(track)) {
    ChartSeries thesis;
    thesis.label = "thesis SLAM (Table 4)";
    thesis.rgb = {150, 150, 150};
    for (size_t k = 0; k < static_cast<size_t>(plan.loops); ++k) {
      thesis.rmse_m.push_back(k < table4[track]["slam_m"].size() ? table4[track]["slam_m"][k].get<double>()
                                                                 : std::nan(""));
    }
    series.push_back(thesis);
  }
  return series;
}

void RenderSeedChart(const StudyPlan& plan, const StudyResult& result, const std::string& track,
                     const std::string& path) {
  StripChartOptions chart;
  chart.title = track + ": each seed, mean over " + std::to_string(plan.configurations.size()) + " configuration" +
                (plan.configurations.size() == 1 ? "" : "s");
  chart.zero_rgb = kOdometryChartRgb;
  WritePng(path, RenderStripChart(SeedChartGroups(plan, result, track), chart));
}

}  // namespace

std::vector<StripGroup> SeedChartGroups(const StudyPlan& plan, const StudyResult& result, const std::string& track) {
  std::vector<StripGroup> groups;
  for (const std::string& e : plan.estimators) {
    if (e == "odometry") continue;
    StripGroup group;
    group.label = e;
    group.rgb = EstimatorRgb(groups.size());
    if (const SeedStatistics* s = FindTrackStatistics(result.seed_statistics, track, e)) {
      for (const SeedValue& v : s->per_seed) group.values.push_back(v.difference_pct);
      group.mean = s->difference_pct.mean;
      group.interval_low = s->difference_pct.ci95_low;
      group.interval_high = s->difference_pct.ci95_high;
    }
    groups.push_back(group);
  }
  return groups;
}

bool HasSeedCharts(const StudyPlan& plan) {
  const auto slam = [](const std::string& e) { return e != "odometry"; };
  return plan.seeds.size() >= 2 && std::any_of(plan.estimators.begin(), plan.estimators.end(), slam);
}

std::string FeaturedConfiguration(const StudyPlan& plan, const StudyResult& result) {
  for (const std::string& c : plan.configurations) {
    if (c == kThesisFinalConfiguration) return c;
  }
  if (!result.ranking.empty()) return result.ranking[0].configuration;
  return plan.configurations.front();
}

void RenderPictures(const StudyPlan& plan, const StudyResult& result, const std::string& phase_dir) {
  const std::string config = FeaturedConfiguration(plan, result);
  const uint64_t seed = plan.seeds.front();
  MakeDirectories(phase_dir + "/snapshots");
  MakeDirectories(phase_dir + "/charts");
  for (const std::string& track : plan.tracks) {
    const StudyRunRecord* featured = FindRun(result.runs, track, config, plan.ranking_estimator, seed);
    RenderRunSnapshot(phase_dir + "/" + featured->run_dir, SnapshotOptions{}, phase_dir + "/snapshots/" + track + ".png");
    ChartOptions chart;
    chart.title = track + ", " + config + ": RMSE at the end of each loop";
    WritePng(phase_dir + "/charts/" + track + ".png",
             RenderLoopErrorChart(LoopErrorSeries(plan, result, track, config, *featured), chart));
    if (HasSeedCharts(plan)) RenderSeedChart(plan, result, track, phase_dir + "/charts/" + track + "_seeds.png");
  }
}

}  // namespace wb
