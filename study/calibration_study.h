#pragma once

// The second seed paper's experiment on the RM3 (shared/seeds/002, section V):
//  1. calibrate place recognition by two turns on the spot at the eight places
//     of simulator/calibration_places.h, and see whether the confidence
//     flags exactly the spoiled and the featureless places (its Fig. 11);
//  2. gate the core SLAM's loop closures by the recognition test with the
//     calibrated threshold, with no gating, and with hand-picked thresholds
//     from too small to too large (its Fig. 10: no closures versus false
//     ones), on the eight and the random track.
//
// `whiskerbench study --phase calibration`. Outputs under
// <output_dir>/calibration/: study.json, report.md, places/<place>/ (each
// calibration's calibration.json, scores.csv, scores.png) and
// runs/<track>/<case>/ (each replay).

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "replay/replay_run.h"
#include "study/dataset_key.h"
#include "study/place_calibration.h"

namespace wb {

struct CalibrationStudyOptions {
  uint64_t seed = 1;
  std::string configuration = "S2";  // the final test's configuration (thesis Table 4)
  std::vector<std::string> places;   // empty: all eight
  std::vector<std::string> tracks = {"eight", "random"};
  int loops = 3;
  // Hand-picked thresholds, in the units of the difference score (mean
  // absolute difference of readings normalised to 0..1): log-spaced over the
  // scores the calibrations measure (docs/place_recognition.md), from one
  // that hardly any true revisit passes to one that every candidate passes.
  std::vector<double> manual_thresholds = {0.0005, 0.001, 0.002, 0.005, 0.01, 0.02};
  int jobs = 1;
  std::string output_dir = "study";
  PlaceCalibrationOptions calibration;  // configuration is set from `configuration`
  ReplayOptions replay;                 // estimator core; place_threshold set per case
};

// The recordings the study needs: one spin per place, one run per track.
std::vector<DatasetKey> CalibrationStudyDatasets(const CalibrationStudyOptions& options);

// Calibrates every place, picks the threshold of the most confident place that
// passed (C >= 1), replays each track with no gating, that threshold (when a
// place passed) and every hand-picked one, writes study.json and report.md,
// and returns study.json's content. on_progress(done, total) after each
// calibration and replay (total counts the calibrated case).
nlohmann::json RunCalibrationStudy(const CalibrationStudyOptions& options,
                                   const std::map<DatasetKey, std::string>& dataset_paths,
                                   const std::function<void(int, int)>& on_progress = {});

}  // namespace wb
