#include "study/place_calibration.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "common/fields.h"
#include "common/file_util.h"
#include "golden/png_io.h"
#include "io/dataset_reader.h"
#include "replay/dataset_parameters.h"
#include "replay/sensor_front_end.h"
#include "robot_model/tracks.h"
#include "robot_model/whisker_configurations.h"
#include "study/place_calibration_outputs.h"
#include "whiskerbench/version.h"

namespace wb {

namespace {

double Yaw(const Eigen::Isometry3d& T) {
  const Eigen::Matrix3d R = T.linear();
  return std::atan2(R(1, 0), R(0, 0));
}

// JSON has no infinity or NaN: null stands for "none".
nlohmann::json Number(double value) { return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(); }

nlohmann::json TurnEndJson(int index, const PlaceCalibrationResult& r, double true_deg) {
  if (index < 0) return nullptr;
  return {{"template", index},
          {"time_s", r.template_time_s[static_cast<size_t>(index)]},
          {"true_turn_deg", Number(true_deg)}};
}

// One template per frame while the robot turns, with its time and true turn
// in *result (and result->turn_start_s).
std::vector<SuperTemplate> TurningTemplates(const std::string& dataset_path, const DatasetReader& reader,
                                            const WhiskerMask& mask, const SuperTemplateOptions& options,
                                            PlaceCalibrationResult* result) {
  const DatasetHeader& header = reader.header();
  HallUnitGeometry geometry;
  HallSensorOptions hall;
  SensorModelFromParameters(header.parameters_json, &geometry, &hall);
  SuperTemplateBuilder builder(options);
  std::vector<SuperTemplate> templates;
  // The behaviour starts after the track's standstill (tracks.h settle_s) and
  // its warm-up turns: the robot knows when, as it commands the turning (the
  // reference heading), and when it stops. (Not the first screw command: at a
  // brick place the follower already corrects the push of the deflected masts
  // while standing.)
  const TrackOptions track_options = TrackOptionsOfDataset(header);
  const double settle_s = track_options.settle_s;
  result->turn_start_s = MakeTrack(track_options).TimeAfterTurning_s(2.0 * M_PI * track_options.spin_warmup_turns);
  bool turning = false;
  double previous_yaw = 0.0, turned_rad = 0.0;
  double last_stamp_s = 0.0;
  reader.ForEachFrame([&](const SimFrame& frame) {
    last_stamp_s = frame.stamp_ns * 1e-9;
    if (!turning) {
      if (frame.stamp_ns * 1e-9 < result->turn_start_s - 1e-9) return;
      turning = true;
      previous_yaw = Yaw(frame.T_world_robot);
    }
    const double yaw = Yaw(frame.T_world_robot);
    turned_rad += std::remainder(yaw - previous_yaw, 2.0 * M_PI);
    previous_yaw = yaw;
    std::vector<NormalisedReading> readings;
    for (int w = 0; w < kNumWhiskers; ++w) {
      if (mask.test(static_cast<size_t>(w))) readings.push_back(NormaliseReading(w, frame.hall_lsb[static_cast<size_t>(w)], hall));
    }
    builder.AddFrame(readings);
    templates.push_back(builder.Current());
    result->template_time_s.push_back(frame.stamp_ns * 1e-9);
    result->true_turn_deg.push_back(std::abs(turned_rad) * 180.0 / M_PI);
  });
  if (!turning) {
    throw std::runtime_error("dataset '" + dataset_path + "' ends before the turning starts at " +
                             std::to_string(result->turn_start_s) + " s");
  }
  // And it ends before the closing standstill: standing, every template
  // repeats the one before, which the detector would take for a turn's end.
  const double turn_end_s = last_stamp_s - settle_s;
  while (templates.size() > 1 && result->template_time_s.back() > turn_end_s + 1e-9) {
    templates.pop_back();
    result->template_time_s.pop_back();
    result->true_turn_deg.pop_back();
  }
  return templates;
}

}  // namespace

bool PlaceCalibrationOptions::IsValid(std::string* why) const {
  return Require(!configuration.empty(), "configuration must name the whiskers of the templates, got an empty name",
                 why);
}

PlaceCalibrationResult CalibratePlace(const std::string& dataset_path, const PlaceCalibrationOptions& options,
                                      const std::string& output_dir) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("place calibration: " + why);
  const WhiskerMask mask = ParseWhiskerConfiguration(options.configuration);
  const DatasetReader reader(dataset_path);
  const DatasetHeader& header = reader.header();
  PlaceCalibrationResult result;
  const std::vector<SuperTemplate> templates = TurningTemplates(dataset_path, reader, mask, options.templates, &result);

  result.calibration = CalibrateFromSpins(templates, options.spin);
  const SpinCalibration& c = result.calibration;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  result.first_turn_end_true_deg = c.first_turn_end >= 0 ? result.true_turn_deg[static_cast<size_t>(c.first_turn_end)] : nan;
  result.second_turn_end_true_deg =
      c.second_turn_end >= 0 ? result.true_turn_deg[static_cast<size_t>(c.second_turn_end)] : nan;

  nlohmann::json j;
  j["whiskerbench_version"] = WHISKERBENCH_VERSION;
  j["dataset"] = dataset_path;
  j["dataset_sha256"] = Sha256OfFile(dataset_path);
  j["configuration"] = options.configuration;
  j["templates"] = templates.size();
  j["window_frames"] = options.templates.window_frames;
  j["min_gap"] = options.spin.min_gap;
  j["k1"] = options.spin.k1;
  j["turn_start_s"] = result.turn_start_s;
  j["first_turn_end"] = TurnEndJson(c.first_turn_end, result, result.first_turn_end_true_deg);
  j["second_turn_end"] = TurnEndJson(c.second_turn_end, result, result.second_turn_end_true_deg);
  j["s_thresh"] = Number(c.threshold.s_thresh);
  j["max_familiar"] = Number(c.threshold.max_familiar);
  j["min_familiar"] = Number(c.threshold.min_familiar);
  j["min_novel"] = Number(c.threshold.min_novel);
  j["confidence"] = Number(c.threshold.confidence);
  j["failed"] = c.failed;
  j["reason"] = c.reason;
  result.json = j;

  if (!output_dir.empty()) {
    MakeDirectories(output_dir);
    WriteFileAtomically(output_dir + "/scores.csv", ScoresCsv(result));
    const std::string title = !options.chart_title.empty()
                                  ? options.chart_title
                                  : header.track + " (seed " + std::to_string(header.seed) + "), " + options.configuration;
    WritePng(output_dir + "/scores.png", ScoresChart(result, title));
    WriteFileAtomically(output_dir + "/calibration.json", j.dump(2) + "\n");
  }
  return result;
}

}  // namespace wb
