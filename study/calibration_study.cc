#include "study/calibration_study.h"

#include <cmath>
#include <limits>
#include <mutex>
#include <sstream>
#include <stdexcept>

#include "common/file_util.h"
#include "common/parallel_for.h"
#include "replay/replay_run.h"
#include "simulator/calibration_places.h"
#include "whiskerbench/version.h"

namespace wb {

namespace {

// The paper's own figures (shared/seeds/002, section V-A), for reference:
// thresholds with which OpenRatSLAM mapped correctly, by hand.
constexpr const char* kPaperRanges = "Office 0.04-0.07, Car Park 0.027-0.07";
// The calibrated threshold may cost at most this much RMSE against the best
// hand-picked one (the place recognition issue's goal).
constexpr double kCalibratedRmseTolerance = 0.05;

std::vector<std::string> PlaceNames(const CalibrationStudyOptions& options) {
  if (!options.places.empty()) return options.places;
  std::vector<std::string> names;
  for (const CalibrationPlace& p : CalibrationPlaces()) names.push_back(p.name);
  return names;
}

std::string Fixed(double value, int digits) {
  if (!std::isfinite(value)) return "-";
  std::ostringstream out;
  out.setf(std::ios::fixed);
  out.precision(digits);
  out << value;
  return out.str();
}

std::string Sig(double value) {
  if (!std::isfinite(value)) return "-";
  std::ostringstream out;
  out.precision(3);
  out << value;
  return out.str();
}

// A number of calibration.json, where null stands for "none" (place_calibration.cc).
double FromJson(const nlohmann::json& value) {
  return value.is_number() ? value.get<double>() : std::numeric_limits<double>::quiet_NaN();
}

// How far the robot had really turned at a detected turn end; NaN when none was found.
double TrueTurnDeg(const nlohmann::json& turn_end) {
  return turn_end.is_object() ? FromJson(turn_end["true_turn_deg"]) : std::numeric_limits<double>::quiet_NaN();
}

struct ThresholdCase {
  std::string name;  // "off", "calibrated", "manual 0.002"
  double place_threshold = 0.0;
};

std::string CaseFolder(const std::string& name) {
  std::string folder;
  for (char ch : name) folder += ch == ' ' ? '_' : ch;
  return folder;
}

std::string ReportMarkdown(const nlohmann::json& study, const CalibrationStudyOptions& options) {
  std::ostringstream md;
  md << "# whiskerbench study: calibration\n\n"
     << "whiskerbench " << WHISKERBENCH_VERSION << "; place recognition calibrated by two turns on the spot "
     << "(shared/seeds/002, eqs 1-9) with the readings of " << options.configuration << ", seed " << options.seed
     << "; docs/place_recognition.md.\n\n";
  md << "## Calibration at " << study["places"].size() << " places (the paper's Fig. 11)\n\n"
     << "C = (MinN - MaxF) / (MaxF - MinF); below 1 the calibration is flagged as failed. Turn ends are found "
     << "from the scores alone; the true turn at them is from the ground truth, for checking only. The paper's "
     << "hand-tuned working ranges (" << kPaperRanges << ") are for its laser/camera templates, for reference only.\n\n"
     << "| place | kind | threshold | confidence C | MinN | MaxF | MinF | first turn end [deg] | second turn end "
        "[deg] | flagged | expected | |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const nlohmann::json& p : study["places"]) {
    const bool flagged = p["failed"];
    const bool expected_flag = !p["expect_confident"].get<bool>();
    md << "| " << p["place"].get<std::string>() << " | " << p["kind"].get<std::string>() << " | "
       << Sig(FromJson(p["s_thresh"])) << " | " << Fixed(FromJson(p["confidence"]), 2) << " | "
       << Sig(FromJson(p["min_novel"])) << " | " << Sig(FromJson(p["max_familiar"])) << " | "
       << Sig(FromJson(p["min_familiar"])) << " | " << Fixed(TrueTurnDeg(p["first_turn_end"]), 1) << " | "
       << Fixed(TrueTurnDeg(p["second_turn_end"]), 1) << " | " << (flagged ? "yes" : "no") << " | "
       << (expected_flag ? "yes" : "no") << " | " << (flagged == expected_flag ? "as expected" : "**not as expected**")
       << " |\n";
  }
  md << "\nWhy a place was flagged:\n\n";
  for (const nlohmann::json& p : study["places"]) {
    if (p["failed"].get<bool>()) md << "- " << p["place"].get<std::string>() << ": " << p["reason"].get<std::string>() << "\n";
  }
  md << "\n";
  for (const nlohmann::json& p : study["places"]) {
    md << "![" << p["place"].get<std::string>() << "](places/" << p["place"].get<std::string>() << "/scores.png)\n";
  }
  md << "\n## Gating loop closures by the recognition test (the paper's Fig. 10)\n\n"
     << "Core SLAM, " << options.configuration << ", " << options.loops << " loops. ";
  if (study["calibrated_threshold"].is_number()) {
    md << "Calibrated threshold " << Sig(study["calibrated_threshold"].get<double>()) << " from place "
       << study["calibrated_place"].get<std::string>() << " (the most confident place not flagged).";
  } else {
    md << "**Every place was flagged, so there is no calibrated threshold**; only the hand-picked ones ran.";
  }
  md << " \"off\": the geometry alone decides.\n\n"
     << "| track | threshold | value | odometry RMSE [m] | estimate RMSE [m] | difference [%] | loop closures "
        "accepted / rejected / false | rejected by recognition |\n|---|---|---|---|---|---|---|---|\n";
  for (const nlohmann::json& r : study["runs"]) {
    md << "| " << r["track"].get<std::string>() << " | " << r["case"].get<std::string>() << " | "
       << (r["place_threshold"].get<double>() > 0 ? Sig(r["place_threshold"]) : "-") << " | "
       << Fixed(r["odom_rmse_m"], 3) << " | " << Fixed(r["est_rmse_m"], 3) << " | " << Fixed(r["difference_pct"], 1)
       << " | " << r["accepted"].get<int>() << " / " << r["rejected"].get<int>() << " / " << r["false"].get<int>()
       << " | " << r["rejected_by_recognition"].get<int>() << " |\n";
  }
  md << "\n";
  for (const nlohmann::json& v : study["verdicts"]) {
    md << "- " << v["track"].get<std::string>() << ": calibrated " << Fixed(v["calibrated_rmse_m"], 3)
       << " m with " << v["calibrated_false"].get<int>() << " false closure(s); best hand-picked "
       << Sig(v["best_manual_threshold"]) << ": " << Fixed(v["best_manual_rmse_m"], 3) << " m; within "
       << Fixed(100.0 * kCalibratedRmseTolerance, 0) << " %: " << (v["within_tolerance"].get<bool>() ? "yes" : "**no**")
       << "\n";
  }
  return md.str();
}

// The recordings: a spin per place, and each track with the spins' hinges,
// so that a threshold calibrated on a spin meets readings of the same physics.
DatasetKey SpinDataset(const CalibrationStudyOptions& options, const std::string& place) {
  return {"spin", 1, options.seed, "", place};
}
DatasetKey TrackDataset(const CalibrationStudyOptions& options, const std::string& track) {
  return {track, options.loops, options.seed, "", ""};
}

}  // namespace

std::vector<DatasetKey> CalibrationStudyDatasets(const CalibrationStudyOptions& options) {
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

  // 1. Calibrate every place, one after the other: each renders its curve
  // offscreen, and one OSMesa context at a time is what golden/ promises.
  PlaceCalibrationOptions calibration = options.calibration;
  calibration.configuration = options.configuration;
  std::vector<nlohmann::json> place_results;
  for (const std::string& name : places) {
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

  // 2. The threshold SLAM uses: the most confident place that passed.
  const nlohmann::json* best = nullptr;
  for (const nlohmann::json& p : place_results) {
    if (!p["failed"].get<bool>() && (best == nullptr || p["confidence"].get<double>() > (*best)["confidence"].get<double>())) {
      best = &p;
    }
  }
  // Without one, the hand-picked thresholds still run: what a user without
  // the calibration would have to choose between.
  const double calibrated = best != nullptr ? (*best)["s_thresh"].get<double>() : 0.0;
  std::vector<ThresholdCase> cases = {{"off", 0.0}};
  if (best != nullptr) cases.push_back({"calibrated", calibrated});
  for (double t : options.manual_thresholds) cases.push_back({"manual " + Sig(t), t});

  total = static_cast<int>(places.size() + options.tracks.size() * cases.size());

  // 3. Replay each track with each case.
  struct Cell {
    std::string track;
    ThresholdCase threshold;
  };
  std::vector<Cell> cells;
  for (const std::string& track : options.tracks) {
    for (const ThresholdCase& c : cases) cells.push_back({track, c});
  }
  std::vector<nlohmann::json> runs(cells.size());
  internal::ParallelFor(cells.size(), options.jobs, [&](size_t i) {
    const Cell& cell = cells[i];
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
    runs[i] = {{"track", cell.track},
               {"case", cell.threshold.name},
               {"place_threshold", cell.threshold.place_threshold},
               {"odom_rmse_m", last["odometry"]["rmse_m"]},
               {"est_rmse_m", last["estimate"]["rmse_m"]},
               {"difference_pct", last["difference_pct"]},
               {"accepted", closures["accepted"]},
               {"rejected", closures["rejected"]},
               {"false", closures["false"]},
               {"rejected_by_recognition", statistics.value("loop_candidates_rejected_by_place_recognition", 0)}};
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
  study["verdicts"] = nlohmann::json::array();
  for (const std::string& track : options.tracks) {
    if (best == nullptr) break;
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
    study["verdicts"].push_back(v);
  }
  WriteFileAtomically(phase_dir + "/study.json", study.dump(2) + "\n");
  WriteFileAtomically(phase_dir + "/report.md", ReportMarkdown(study, options));
  return study;
}

}  // namespace wb
