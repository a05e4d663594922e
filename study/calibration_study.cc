#include "study/calibration_study.h"

#include <cmath>
#include <mutex>
#include <sstream>
#include <stdexcept>

#include "common/file_util.h"
#include "common/parallel_for.h"
#include "replay/replay_run.h"
#include "simulator/calibration_places.h"
#include "study/calibration_report.h"
#include "study/option_rules.h"
#include "study/report_format.h"
#include "whiskerbench/version.h"

namespace wb {

namespace {

std::vector<std::string> PlaceNames(const CalibrationStudyOptions& options) {
  if (!options.places.empty()) return options.places;
  std::vector<std::string> names;
  for (const CalibrationPlace& p : CalibrationPlaces()) names.push_back(p.name);
  return names;
}

struct ThresholdCase {
  std::string name;  // "off", "calibrated", "manual 0.002"
  double place_threshold = 0.0;
};

// One replay: a track with a threshold case.
struct Cell {
  std::string track;
  ThresholdCase threshold;
};

std::string CaseFolder(const std::string& name) {
  std::string folder;
  for (char ch : name) folder += ch == ' ' ? '_' : ch;
  return folder;
}

// The recordings: a spin per place, and each track with the spins' hinges,
// so that a threshold calibrated on a spin meets readings of the same physics.
DatasetKey SpinDataset(const CalibrationStudyOptions& options, const std::string& place) {
  return {"spin", 1, options.seed, "", place};
}
DatasetKey TrackDataset(const CalibrationStudyOptions& options, const std::string& track) {
  return {track, options.loops, options.seed, "", ""};
}

void CheckOptions(const CalibrationStudyOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("calibration study: " + why);
}

// Every place's calibration.json content, with what the place is and what is
// expected of it. One after the other: each renders its curve offscreen, and
// one OSMesa context at a time is what golden/ promises.
std::vector<nlohmann::json> CalibrateEveryPlace(const CalibrationStudyOptions& options,
                                                const std::map<DatasetKey, std::string>& dataset_paths,
                                                const std::string& phase_dir, const std::function<void()>& progress) {
  PlaceCalibrationOptions calibration = options.calibration;
  calibration.configuration = options.configuration;
  std::vector<nlohmann::json> place_results;
  for (const std::string& name : PlaceNames(options)) {
    const CalibrationPlace& place = FindCalibrationPlace(name);
    const std::string path = dataset_paths.at(SpinDataset(options, place.name));
    calibration.chart_title = place.name + " (" + place.kind + "), " + options.configuration;
    const PlaceCalibrationResult r = CalibratePlace(path, calibration, phase_dir + "/places/" + place.name);
    nlohmann::json j = r.json;
    j["place"] = place.name;
    j["kind"] = place.kind;
    j["description"] = place.description;
    j["expect_confident"] = place.expect_confident;
    place_results.push_back(j);
    progress();
  }
  return place_results;
}

// The threshold SLAM uses: that of the most confident place that passed; null if none did.
const nlohmann::json* MostConfidentPlace(const std::vector<nlohmann::json>& place_results) {
  const nlohmann::json* best = nullptr;
  for (const nlohmann::json& p : place_results) {
    if (!p["failed"].get<bool>() && (best == nullptr || p["confidence"].get<double>() > (*best)["confidence"].get<double>())) {
      best = &p;
    }
  }
  return best;
}

// One track's replay with one threshold case: its line of study.json's runs.
nlohmann::json ReplayCase(const CalibrationStudyOptions& options, const std::map<DatasetKey, std::string>& dataset_paths,
                          const std::string& phase_dir, const Cell& cell) {
  ReplayOptions replay = options.replay;
  replay.configuration = options.configuration;
  replay.estimator = "core";
  if (cell.threshold.place_threshold > 0.0) replay.estimator_parameters["place_threshold"] = cell.threshold.place_threshold;
  const std::string path = dataset_paths.at(TrackDataset(options, cell.track));
  const ReplayResult result =
      RunReplay(path, replay, phase_dir + "/runs/" + cell.track + "/" + CaseFolder(cell.threshold.name));
  const nlohmann::json json = ToJson(result.run);
  const nlohmann::json& last = json["per_loop"].back();
  const nlohmann::json& closures = json["loop_closures"];
  const nlohmann::json& statistics = json["estimator_statistics"];
  return {{"track", cell.track},
          {"case", cell.threshold.name},
          {"place_threshold", cell.threshold.place_threshold},
          {"odom_rmse_m", last["odometry"]["rmse_m"]},
          {"est_rmse_m", last["estimate"]["rmse_m"]},
          {"difference_pct", last["difference_pct"]},
          {"accepted", closures["accepted"]},
          {"rejected", closures["rejected"]},
          {"false", closures["false"]},
          {"rejected_by_recognition", statistics.value("loop_candidates_rejected_by_place_recognition", 0)}};
}

// Per track: the calibrated threshold's RMSE against the best hand-picked one's.
nlohmann::json Verdicts(const CalibrationStudyOptions& options, const std::vector<nlohmann::json>& runs) {
  nlohmann::json verdicts = nlohmann::json::array();
  for (const std::string& track : options.tracks) {
    const nlohmann::json* with_calibrated = nullptr;
    const nlohmann::json* best_manual = nullptr;
    for (const nlohmann::json& r : runs) {
      if (r["track"] != track) continue;
      if (r["case"] == "calibrated") with_calibrated = &r;
      if (r["case"].get<std::string>().rfind("manual", 0) == 0 &&
          (best_manual == nullptr || r["est_rmse_m"].get<double>() < (*best_manual)["est_rmse_m"].get<double>())) {
        best_manual = &r;
      }
    }
    nlohmann::json v = {{"track", track},
                        {"calibrated_rmse_m", (*with_calibrated)["est_rmse_m"]},
                        {"calibrated_false", (*with_calibrated)["false"]}};
    if (best_manual != nullptr) {
      v["best_manual_threshold"] = (*best_manual)["place_threshold"];
      v["best_manual_rmse_m"] = (*best_manual)["est_rmse_m"];
      v["within_tolerance"] = (*with_calibrated)["est_rmse_m"].get<double>() <=
                              (1.0 + kCalibratedRmseTolerance) * (*best_manual)["est_rmse_m"].get<double>();
    }
    verdicts.push_back(v);
  }
  return verdicts;
}

}  // namespace

bool CalibrationStudyOptions::IsValid(std::string* why) const {
  for (double t : manual_thresholds) {
    std::ostringstream value;
    value << t;
    // 0 would be "off": the replay gates only by a positive threshold.
    if (!Require(std::isfinite(t) && t > 0.0, "manual_thresholds must be positive and finite, got " + value.str(), why)) {
      return false;
    }
  }
  return Require(loops >= 1 && loops <= 20, "loops must be 1..20, got " + std::to_string(loops), why) &&
         Require(jobs >= 1, "jobs must be at least 1, got " + std::to_string(jobs), why) &&
         Require(!output_dir.empty(), "output_dir must name a folder, got an empty name", why) &&
         ListsEachOnce(places, "places", why) && ListsEachOnce(tracks, "tracks", why);
}

std::vector<DatasetKey> CalibrationStudyDatasets(const CalibrationStudyOptions& options) {
  CheckOptions(options);
  std::vector<DatasetKey> keys;
  for (const std::string& place : PlaceNames(options)) {
    FindCalibrationPlace(place);  // an unknown place fails before any work
    keys.push_back(SpinDataset(options, place));
  }
  for (const std::string& track : options.tracks) keys.push_back(TrackDataset(options, track));
  return keys;
}

nlohmann::json RunCalibrationStudy(const CalibrationStudyOptions& options,
                                   const std::map<DatasetKey, std::string>& dataset_paths,
                                   const std::function<void(int, int)>& on_progress) {
  CheckOptions(options);
  const std::string phase_dir = options.output_dir + "/calibration";
  MakeDirectories(phase_dir + "/places");
  const std::vector<std::string> places = PlaceNames(options);
  // Counting the calibrated case, which runs only when a place passed; set exactly once the calibrations are done.
  int total = static_cast<int>(places.size() + options.tracks.size() * (2 + options.manual_thresholds.size()));
  std::mutex mutex;
  int done = 0;
  auto progress = [&] {
    std::lock_guard<std::mutex> lock(mutex);
    ++done;
    if (on_progress) on_progress(done, total);
  };

  // 1. Calibrate every place.
  const std::vector<nlohmann::json> place_results = CalibrateEveryPlace(options, dataset_paths, phase_dir, progress);

  // 2. The threshold SLAM uses: the most confident place that passed.
  const nlohmann::json* best = MostConfidentPlace(place_results);
  // Without one, the hand-picked thresholds still run: what a user without
  // the calibration would have to choose between.
  const double calibrated = best != nullptr ? (*best)["s_thresh"].get<double>() : 0.0;
  std::vector<ThresholdCase> cases = {{"off", 0.0}};
  if (best != nullptr) cases.push_back({"calibrated", calibrated});
  for (double t : options.manual_thresholds) cases.push_back({"manual " + Significant(t), t});

  total = static_cast<int>(places.size() + options.tracks.size() * cases.size());

  // 3. Replay each track with each case.
  std::vector<Cell> cells;
  for (const std::string& track : options.tracks) {
    for (const ThresholdCase& c : cases) cells.push_back({track, c});
  }
  std::vector<nlohmann::json> runs(cells.size());
  internal::ParallelFor(cells.size(), options.jobs, [&](size_t i) {
    runs[i] = ReplayCase(options, dataset_paths, phase_dir, cells[i]);
    progress();
  });

  nlohmann::json study;
  study["whiskerbench_version"] = WHISKERBENCH_VERSION;
  study["phase"] = "calibration";
  study["seed"] = options.seed;
  study["configuration"] = options.configuration;
  study["loops"] = options.loops;
  study["places"] = place_results;
  study["calibrated_place"] = best != nullptr ? (*best)["place"] : nlohmann::json();
  study["calibrated_threshold"] = best != nullptr ? nlohmann::json(calibrated) : nlohmann::json();
  study["runs"] = runs;
  study["verdicts"] = best != nullptr ? Verdicts(options, runs) : nlohmann::json::array();
  WriteFileAtomically(phase_dir + "/study.json", study.dump(2) + "\n");
  WriteFileAtomically(phase_dir + "/report.md", CalibrationReportMarkdown(study, options));
  return study;
}

}  // namespace wb
