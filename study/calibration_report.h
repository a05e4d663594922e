#pragma once

// The calibration study's report.md (study/calibration_study.h): every
// place's calibration beside what was expected of it (the paper's Fig. 11),
// and the gated replays with their verdicts (its Fig. 10).

#include <string>

#include <nlohmann/json.hpp>

#include "study/calibration_study.h"

namespace wb {

// From the study's study.json content.
std::string CalibrationReportMarkdown(const nlohmann::json& study, const CalibrationStudyOptions& options);

}  // namespace wb
