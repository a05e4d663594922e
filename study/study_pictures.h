#pragma once

// The pictures of a study's report: per track a snapshot of the featured
// configuration's run and a chart of its error per loop, and, with several
// seeds, a strip chart of each seed's difference to odometry.

#include <string>
#include <vector>

#include "golden/strip_chart.h"
#include "study/study_plan.h"
#include "study/study_result.h"

namespace wb {

// The configuration the pictures show: S2 (the thesis's final choice) where
// it runs, else the best ranked.
std::string FeaturedConfiguration(const StudyPlan& plan, const StudyResult& result);

// Whether RenderPictures draws the seed charts: at least 2 seeds and an
// estimator other than odometry.
bool HasSeedCharts(const StudyPlan& plan);

// The seed chart's groups of `track`: per estimator but odometry, in the
// plan's order, the seeds of StatisticsOverSeeds' per-track group without
// faults (each the mean over the configurations) with its mean and interval.
std::vector<StripGroup> SeedChartGroups(const StudyPlan& plan, const StudyResult& result, const std::string& track);

// Per track: the snapshot of the ranking estimator's run of the featured
// configuration (first seed), and its error per loop beside odometry, the
// other estimators and, in the final test, the thesis's Table 4. Writes
// <phase_dir>/snapshots/<track>.png and <phase_dir>/charts/<track>.png. When
// HasSeedCharts, also <phase_dir>/charts/<track>_seeds.png: per estimator but
// odometry, each seed's difference to odometry (final loop, mean over the
// configurations; without faults), with the mean and 95 % interval of the
// report's seed table (result.seed_statistics).
void RenderPictures(const StudyPlan& plan, const StudyResult& result, const std::string& phase_dir);

}  // namespace wb
