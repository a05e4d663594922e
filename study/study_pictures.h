#pragma once

// The pictures of a study's report: per track a snapshot of the featured
// configuration's run and a chart of its error per loop.

#include <string>

#include "study/study_plan.h"
#include "study/study_result.h"

namespace wb {

// The configuration the pictures show: S2 (the thesis's final choice) where
// it runs, else the best ranked.
std::string FeaturedConfiguration(const StudyPlan& plan, const StudyResult& result);

// Per track: the snapshot of the ranking estimator's run of the featured
// configuration (first seed), and its error per loop beside odometry, the
// other estimators and, in the final test, the thesis's Table 4. Writes
// <phase_dir>/snapshots/<track>.png and <phase_dir>/charts/<track>.png.
void RenderPictures(const StudyPlan& plan, const StudyResult& result, const std::string& phase_dir);

}  // namespace wb
