#include "study/calibration_report.h"

#include <limits>
#include <sstream>

#include "study/report_format.h"
#include "whiskerbench/version.h"

namespace wb {

namespace {

// The paper's own figures [jacobson2013: sec. V-A], for reference:
// thresholds with which OpenRatSLAM mapped correctly, by hand.
constexpr const char* kPaperRanges = "Office 0.04-0.07, Car Park 0.027-0.07";

// A number of calibration.json, where null stands for "none" (place_calibration.cc).
double FromJson(const nlohmann::json& value) {
  return value.is_number() ? value.get<double>() : std::numeric_limits<double>::quiet_NaN();
}

// How far the robot had really turned at a detected turn end; NaN when none was found.
double TrueTurnDeg(const nlohmann::json& turn_end) {
  return turn_end.is_object() ? FromJson(turn_end["true_turn_deg"]) : std::numeric_limits<double>::quiet_NaN();
}

void PlacesSection(std::ostringstream& md, const nlohmann::json& study) {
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
       << Significant(FromJson(p["s_thresh"])) << " | " << FixedOrDash(FromJson(p["confidence"]), 2) << " | "
       << Significant(FromJson(p["min_novel"])) << " | " << Significant(FromJson(p["max_familiar"])) << " | "
       << Significant(FromJson(p["min_familiar"])) << " | " << FixedOrDash(TrueTurnDeg(p["first_turn_end"]), 1) << " | "
       << FixedOrDash(TrueTurnDeg(p["second_turn_end"]), 1) << " | " << (flagged ? "yes" : "no") << " | "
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
}

void GatingSection(std::ostringstream& md, const nlohmann::json& study, const CalibrationStudyOptions& options) {
  md << "\n## Gating loop closures by the recognition test (the paper's Fig. 10)\n\n"
     << "Core SLAM, " << options.configuration << ", " << options.loops << " loops. ";
  if (study["calibrated_threshold"].is_number()) {
    md << "Calibrated threshold " << Significant(study["calibrated_threshold"].get<double>()) << " from place "
       << study["calibrated_place"].get<std::string>() << " (the most confident place not flagged).";
  } else {
    md << "**Every place was flagged, so there is no calibrated threshold**; only the hand-picked ones ran.";
  }
  md << " \"off\": the geometry alone decides.\n\n"
     << "| track | threshold | value | odometry RMSE [m] | estimate RMSE [m] | difference [%] | loop closures "
        "accepted / rejected / false | rejected by recognition |\n|---|---|---|---|---|---|---|---|\n";
  for (const nlohmann::json& r : study["runs"]) {
    md << "| " << r["track"].get<std::string>() << " | " << r["case"].get<std::string>() << " | "
       << (r["place_threshold"].get<double>() > 0 ? Significant(r["place_threshold"]) : "-") << " | "
       << FixedOrDash(r["odom_rmse_m"], 3) << " | " << FixedOrDash(r["est_rmse_m"], 3) << " | "
       << FixedOrDash(r["difference_pct"], 1) << " | " << r["accepted"].get<int>() << " / "
       << r["rejected"].get<int>() << " / " << r["false"].get<int>() << " | "
       << r["rejected_by_recognition"].get<int>() << " |\n";
  }
  md << "\n";
  for (const nlohmann::json& v : study["verdicts"]) {
    md << "- " << v["track"].get<std::string>() << ": calibrated " << FixedOrDash(v["calibrated_rmse_m"], 3)
       << " m with " << v["calibrated_false"].get<int>() << " false closure(s); best hand-picked "
       << Significant(v["best_manual_threshold"]) << ": " << FixedOrDash(v["best_manual_rmse_m"], 3) << " m; within "
       << FixedOrDash(100.0 * kCalibratedRmseTolerance, 0) << " %: "
       << (v["within_tolerance"].get<bool>() ? "yes" : "**no**") << "\n";
  }
}

}  // namespace

std::string CalibrationReportMarkdown(const nlohmann::json& study, const CalibrationStudyOptions& options) {
  std::ostringstream md;
  md << "# whiskerbench study: calibration\n\n"
     << "whiskerbench " << WHISKERBENCH_VERSION << "; place recognition calibrated by two turns on the spot "
     << "[jacobson2013: eqs. 1-9] with the readings of " << options.configuration << ", seed " << options.seed
     << "; docs/place_recognition.md.\n\n";
  PlacesSection(md, study);
  GatingSection(md, study, options);
  return md.str();
}

}  // namespace wb
