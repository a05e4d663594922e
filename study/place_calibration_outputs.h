#pragma once

// The files of a place calibration besides calibration.json: the scores per
// template as CSV and their curve as a picture (the paper's Figs 4 and 12).

#include <string>

#include "golden/image.h"
#include "study/place_calibration.h"

namespace wb {

// scores.csv: per template the time, the true turn, the scores and the region.
std::string ScoresCsv(const PlaceCalibrationResult& r);

// scores.png: the minimum and the filtered detection score over the time since
// the turning began, with the turns found and the threshold.
Image ScoresChart(const PlaceCalibrationResult& r, const std::string& title);

}  // namespace wb
