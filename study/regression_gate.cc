#include "study/regression_gate.h"

#include <cmath>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>
#include <tuple>
#include <type_traits>

#include "common/file_util.h"
#include "common/option_rules.h"
#include "study/report_format.h"
#include "study/study_record.h"

namespace wb {
namespace {

[[noreturn]] void Refuse(const std::string& path, const std::string& what) {
  throw std::runtime_error("baseline '" + path + "': " + what);
}

// object[key] of the type T the gate reads, or a refusal naming where it is missing or mistyped.
template <typename T>
T Get(const nlohmann::json& object, const std::string& where, const char* key, const std::string& path) {
  if (!object.contains(key)) {
    Refuse(path, where + " has no \"" + key + "\"; expected a run record of whiskerbench study's study.json");
  }
  const nlohmann::json& value = object[key];
  bool ok = false;
  const char* expected = "";
  if constexpr (std::is_same_v<T, std::string>) {
    ok = value.is_string();
    expected = "a string";
  } else if constexpr (std::is_same_v<T, nlohmann::json>) {
    ok = value.is_object();
    expected = "an object";
  } else if constexpr (std::is_unsigned_v<T>) {
    ok = value.is_number_unsigned();
    expected = "a whole number >= 0";
  } else if constexpr (std::is_integral_v<T>) {
    ok = value.is_number_integer();
    expected = "a whole number";
  } else {
    ok = value.is_number();
    expected = "a number";
  }
  if (!ok) Refuse(path, where + "." + key + " is " + value.dump() + "; expected " + expected);
  return value.get<T>();
}

CellRegression Compared(const StudyRunRecord& baseline, const StudyRunRecord& run, double max_regression_pct) {
  CellRegression c;
  c.cell = CellIdOf(run);
  c.baseline_est_rmse_m = baseline.est_rmse_m;
  c.est_rmse_m = run.est_rmse_m;
  const double growth_m = run.est_rmse_m - baseline.est_rmse_m;
  c.est_rmse_change_pct = baseline.est_rmse_m > 0.0 ? growth_m / baseline.est_rmse_m * 100.0
                          : growth_m > 0.0          ? std::numeric_limits<double>::infinity()
                                                    : 0.0;
  c.baseline_closures_false = baseline.closures_false;
  c.closures_false = run.closures_false;
  // Written so that a NaN error regresses.
  c.rmse_regressed = !(run.est_rmse_m <= baseline.est_rmse_m * (1.0 + max_regression_pct / 100.0));
  c.closures_regressed = run.closures_false > baseline.closures_false;
  return c;
}

std::map<StudyCellId, const StudyRunRecord*> ByCell(const std::vector<StudyRunRecord>& runs, const char* which) {
  std::map<StudyCellId, const StudyRunRecord*> by_cell;
  for (const StudyRunRecord& run : runs) {
    if (!by_cell.emplace(CellIdOf(run), &run).second) {
      throw std::invalid_argument(std::string(which) + " lists " + CellName(CellIdOf(run)) +
                                  " twice; expected each cell once");
    }
  }
  return by_cell;
}

nlohmann::json CellJson(const StudyCellId& c) {
  return {{"track", c.track}, {"seed", c.seed}, {"config", c.config}, {"estimator", c.estimator}, {"faults", c.faults}};
}

nlohmann::json CellsJson(const std::vector<StudyCellId>& cells) {
  nlohmann::json list = nlohmann::json::array();
  for (const StudyCellId& c : cells) list.push_back(CellJson(c));
  return list;
}

std::string CellNames(const std::vector<StudyCellId>& cells) {
  std::vector<std::string> names;
  for (const StudyCellId& c : cells) names.push_back(CellName(c));
  return JoinNames(names);
}

}  // namespace

bool RegressionGateOptions::IsValid(std::string* why) const {
  return (std::isfinite(max_regression_pct) && max_regression_pct >= 0.0) ||
         Require(false, "max_regression_pct must be a finite number >= 0, got " + NumberText(max_regression_pct), why);
}

bool StudyCellId::operator<(const StudyCellId& o) const {
  return std::tie(track, seed, config, estimator, faults) < std::tie(o.track, o.seed, o.config, o.estimator, o.faults);
}

StudyCellId CellIdOf(const StudyRunRecord& run) { return {run.track, run.seed, run.config, run.estimator, run.faults}; }

std::string CellName(const StudyCellId& c) {
  return c.track + " " + c.config + " " + c.estimator + " seed " + std::to_string(c.seed) +
         (c.faults == "none" ? "" : ", faults " + c.faults);
}

std::vector<StudyRunRecord> ReadBaselineRuns(const std::string& path) {
  nlohmann::json study;
  try {
    study = nlohmann::json::parse(ReadFileToString(path));
  } catch (const nlohmann::json::parse_error& e) {
    Refuse(path, "not valid JSON at byte " + std::to_string(e.byte));
  }
  if (!study.is_object() || !study.contains("runs") || !study["runs"].is_array()) {
    Refuse(path, "no \"runs\" list; expected the study.json of whiskerbench study");
  }
  std::vector<StudyRunRecord> runs;
  for (size_t i = 0; i < study["runs"].size(); ++i) {
    const nlohmann::json& run = study["runs"][i];
    const std::string where = "runs[" + std::to_string(i) + "]";
    if (!run.is_object()) Refuse(path, where + " is " + run.dump() + "; expected a run record");
    StudyRunRecord r;
    r.track = Get<std::string>(run, where, "track", path);
    r.seed = Get<uint64_t>(run, where, "seed", path);
    r.config = Get<std::string>(run, where, "config", path);
    r.estimator = Get<std::string>(run, where, "estimator", path);
    r.faults = Get<std::string>(run, where, "faults", path);
    r.est_rmse_m = Get<double>(run, where, "est_rmse_m", path);
    const nlohmann::json closures = Get<nlohmann::json>(run, where, "loop_closures", path);
    r.closures_false = Get<int>(closures, where + ".loop_closures", "false", path);
    runs.push_back(r);
  }
  return runs;
}

RegressionReport CompareWithBaseline(const std::vector<StudyRunRecord>& baseline,
                                     const std::vector<StudyRunRecord>& study, const RegressionGateOptions& options) {
  ThrowUnlessValid("regression gate", options);
  const std::map<StudyCellId, const StudyRunRecord*> baseline_cells = ByCell(baseline, "the baseline");
  const std::map<StudyCellId, const StudyRunRecord*> study_cells = ByCell(study, "the study");
  RegressionReport report;
  report.options = options;
  for (const StudyRunRecord& run : study) {
    const auto before = baseline_cells.find(CellIdOf(run));
    if (before == baseline_cells.end()) {
      report.not_in_baseline.push_back(CellIdOf(run));
      continue;
    }
    ++report.cells_compared;
    const CellRegression c = Compared(*before->second, run, options.max_regression_pct);
    if (c.rmse_regressed || c.closures_regressed) report.regressed.push_back(c);
  }
  for (const StudyRunRecord& run : baseline) {
    if (study_cells.count(CellIdOf(run)) == 0) report.not_in_study.push_back(CellIdOf(run));
  }
  return report;
}

std::string RegressionText(const CellRegression& r, double max_regression_pct) {
  std::string text = CellName(r.cell) + ":";
  if (r.rmse_regressed) {
    text += " estimate RMSE " + Fixed(r.est_rmse_m, 6) + " m, baseline " + Fixed(r.baseline_est_rmse_m, 6) + " m (" +
            Pct(r.est_rmse_change_pct) + " %, allowed " + Pct(max_regression_pct) + " %)";
  }
  if (r.closures_regressed) {
    text += std::string(r.rmse_regressed ? ";" : "") + " false loop closures " + std::to_string(r.closures_false) +
            ", baseline " + std::to_string(r.baseline_closures_false);
  }
  return text;
}

nlohmann::json ToJson(const RegressionReport& report) {
  nlohmann::json regressed = nlohmann::json::array();
  for (const CellRegression& r : report.regressed) {
    nlohmann::json cell = CellJson(r.cell);
    cell.update({{"baseline_est_rmse_m", r.baseline_est_rmse_m},
                 {"est_rmse_m", r.est_rmse_m},
                 {"est_rmse_change_pct", r.est_rmse_change_pct},
                 {"baseline_closures_false", r.baseline_closures_false},
                 {"closures_false", r.closures_false},
                 {"rmse_regressed", r.rmse_regressed},
                 {"closures_regressed", r.closures_regressed}});
    regressed.push_back(cell);
  }
  return {{"baseline", report.options.baseline_path},
          {"max_regression_pct", report.options.max_regression_pct},
          {"cells_compared", report.cells_compared},
          {"passed", report.passed()},
          {"regressed", regressed},
          {"not_in_baseline", CellsJson(report.not_in_baseline)},
          {"not_in_study", CellsJson(report.not_in_study)}};
}

std::string RegressionsMarkdown(const RegressionReport& report) {
  std::ostringstream md;
  md << "\n## Regressions against the baseline\n\nBaseline `" << report.options.baseline_path << "`: "
     << report.cells_compared
     << " cell(s) in both studies, matched by track, seed, configuration, estimator and fault case. A cell regresses "
        "when its estimate RMSE at the end of the final loop exceeds the baseline's by more than "
     << Fixed(report.options.max_regression_pct, 1) << " %, or when it accepted more false loop closures.\n\n";
  if (report.passed()) {
    md << "No cell regressed.\n";
  } else {
    md << "**" << report.regressed.size() << " cell(s) regressed:**\n\n| track | seed | config | estimator | faults | "
          "estimate RMSE [m] | baseline [m] | change [%] | false closures | baseline | regressed |\n"
          "|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const CellRegression& r : report.regressed) {
      md << "| " << r.cell.track << " | " << r.cell.seed << " | " << r.cell.config << " | " << r.cell.estimator
         << " | " << r.cell.faults << " | " << Fixed(r.est_rmse_m, 6) << " | " << Fixed(r.baseline_est_rmse_m, 6)
         << " | " << Pct(r.est_rmse_change_pct) << " | " << r.closures_false << " | " << r.baseline_closures_false
         << " | "
         << (r.rmse_regressed && r.closures_regressed ? "RMSE, false closures"
             : r.rmse_regressed                       ? "RMSE"
                                                      : "false closures")
         << " |\n";
    }
  }
  if (!report.not_in_baseline.empty()) {
    md << "\nNot in the baseline (no regression): " << CellNames(report.not_in_baseline) << ".\n";
  }
  if (!report.not_in_study.empty()) {
    md << "\nIn the baseline only, not run here (no regression): " << CellNames(report.not_in_study) << ".\n";
  }
  return md.str();
}

}  // namespace wb
