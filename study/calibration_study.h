#pragma once

// The experiment of [jacobson2013: sec. V] on the RM3:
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
#include "study/seed_roles.h"

namespace wb {

// The calibrated threshold may cost at most this much RMSE against the best
// hand-picked one (the place recognition issue's goal).
inline constexpr double kCalibratedRmseTolerance = 0.05;

struct CalibrationStudyOptions {
  // Of every recording: a development seed, since the study compares hand-picked
  // thresholds with the calibrated one, which is tuning (seed_roles.h).
  uint64_t seed = kFirstDevelopmentSeed;
  std::string configuration = "S2";  // the final test's configuration (thesis Table 4)
  std::vector<std::string> places;   // empty: all eight
  // Experiment 2's tracks (above): the gated loop closures are theirs.
  std::vector<std::string> tracks = {"eight", "random"};
  int loops = 3;  // as phases 1 and 2 (thesis 3.4), so the tracks' recordings are theirs
  // Hand-picked thresholds, in the units of the difference score (mean
  // absolute difference of readings normalised to 0..1): log-spaced over the
  // scores the calibrations measure (docs/place_recognition.md), from one
  // that hardly any true revisit passes to one that every candidate passes.
  std::vector<double> manual_thresholds = {0.0005, 0.001, 0.002, 0.005, 0.01, 0.02};
  int jobs = 1;  // replays in parallel (the calibrations run one at a time); results do not depend on it
  std::string output_dir = "study";  // <output_dir>/calibration/, beside the other phases
  PlaceCalibrationOptions calibration;  // configuration is set from `configuration`
  ReplayOptions replay;                 // estimator core; place_threshold set per case

  bool IsValid(std::string* why) const;
};

// The recordings the study needs: one spin per place, one run per track.
// Throws std::invalid_argument for options that are not valid or an unknown place.
std::vector<DatasetKey> CalibrationStudyDatasets(const CalibrationStudyOptions& options);

// Calibrates every place, picks the threshold of the most confident place that
// passed (C >= 1), replays each track with no gating, that threshold (when a
// place passed) and every hand-picked one, writes study.json and report.md,
// and returns study.json's content. on_progress(done, total) after each
// calibration and replay (total counts the calibrated case). Throws
// std::invalid_argument for options that are not valid.
nlohmann::json RunCalibrationStudy(const CalibrationStudyOptions& options,
                                   const std::map<DatasetKey, std::string>& dataset_paths,
                                   const std::function<void(int, int)>& on_progress = {});

}  // namespace wb
