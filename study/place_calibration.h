#pragma once

// Calibrating place recognition on a recording of two full turns on the spot
// (`whiskerbench simulate --place P`): the behaviour of [jacobson2013: sec. III, eqs. 1-9]
// on the raw fields of one whisker
// configuration, one template per frame while the robot turns (after the
// track's opening standstill, before its closing one). The robot knows when
// it starts and stops turning (it commands it);
// when each turn ends it finds from the difference scores alone
// (slam/place_recognition/place_recognition.h CalibrateFromSpins), never from odometry. The
// ground truth is read only to report how far the robot had really turned at
// the detected ends.
//
// Outputs in the output folder: scores.csv (per template: time, true turn,
// the scores and the region), scores.png (the curve, like the paper's Figs 4
// and 12) and calibration.json (written last).

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "slam/place_recognition/place_recognition.h"

namespace wb {

struct PlaceCalibrationOptions {
  // The whiskers whose readings make the templates: the final test's (thesis Table 4).
  std::string configuration = "S2";
  SuperTemplateOptions templates;  // checked by SuperTemplateBuilder
  SpinCalibrationOptions spin;     // checked by CalibrateFromSpins
  std::string chart_title;  // of scores.png; empty: the dataset's track, seed and the configuration

  bool IsValid(std::string* why) const;
};

struct PlaceCalibrationResult {
  SpinCalibration calibration;
  double turn_start_s = 0.0;  // end of the standstill and the warm-up turns (tracks.h), on the dataset's time base
  std::vector<double> template_time_s;  // per template
  // Heading the robot had really turned since turn_start_s at each template
  // (ground truth, unwrapped), and at the detected turn ends (NaN if none).
  std::vector<double> true_turn_deg;
  double first_turn_end_true_deg = 0.0;
  double second_turn_end_true_deg = 0.0;
  nlohmann::json json;  // the content of calibration.json
};

// Throws std::runtime_error / std::invalid_argument with a clear message for
// options that are not valid, a bad dataset, configuration or output folder,
// or a recording that ends before the turning starts. `output_dir` empty: no files.
PlaceCalibrationResult CalibratePlace(const std::string& dataset_path, const PlaceCalibrationOptions& options,
                                      const std::string& output_dir);

}  // namespace wb
