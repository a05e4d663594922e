#pragma once

// A study's report.md: the grid, every estimator on every track, and the
// phase's tables (ranking, side whiskers, per loop; the final test's Tables 4
// and 6; the fault cases) beside the thesis's published figures.

#include <string>

#include "study/study_plan.h"
#include "study/study_result.h"

namespace wb {

// `pictures`: link the snapshots and charts that RenderPictures wrote.
std::string ReportMarkdown(const StudyPlan& plan, const StudyResult& result, bool pictures);

}  // namespace wb
