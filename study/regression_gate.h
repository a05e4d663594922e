#pragma once

// A study against an earlier one (its study.json), for a SLAM author's CI:
// `study --baseline OLD/study.json --max-regression PCT` fails when a cell's
// estimate got worse. Cells are matched by (track, seed, configuration,
// estimator, fault case). A cell regresses when its estimate RMSE at the end
// of the final loop (thesis eq. 1) exceeds the baseline's by more than PCT
// percent, or when it accepted more false loop closures. A cell in only one of
// the two studies is listed, but is no regression.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace wb {

struct StudyRunRecord;  // study_record.h, which needs study_options.h, which holds the gate's options

struct RegressionGateOptions {
  // study.json of the earlier study; empty: no gate.
  std::string baseline_path;
  // How much a cell's estimate RMSE may grow, in percent of the baseline's.
  // 0: a study is deterministic (the same build and recordings give the same
  // bytes), so any growth is a change of the code.
  double max_regression_pct = 0.0;

  bool enabled() const { return !baseline_path.empty(); }
  bool IsValid(std::string* why) const;
};

// What matches a cell of one study with the same cell of another.
struct StudyCellId {
  std::string track;
  uint64_t seed = 0;
  std::string config;
  std::string estimator;
  std::string faults;  // the fault case's name, "none" outside the fault study

  bool operator<(const StudyCellId& other) const;
};

StudyCellId CellIdOf(const StudyRunRecord& run);
// "line S2 core seed 1", with ", faults <case>" unless the case is "none".
std::string CellName(const StudyCellId& cell);

// A cell that got worse than the baseline's.
struct CellRegression {
  StudyCellId cell;
  double baseline_est_rmse_m = 0.0;
  double est_rmse_m = 0.0;
  // (est - baseline) / baseline x 100; infinite when the baseline's is 0 and this one is not.
  double est_rmse_change_pct = 0.0;
  int baseline_closures_false = 0;
  int closures_false = 0;
  bool rmse_regressed = false;      // by more than max_regression_pct
  bool closures_regressed = false;  // more false loop closures
};

struct RegressionReport {
  RegressionGateOptions options;
  size_t cells_compared = 0;             // in both studies
  std::vector<CellRegression> regressed;  // in the study's order
  std::vector<StudyCellId> not_in_baseline;  // new cells, in the study's order
  std::vector<StudyCellId> not_in_study;     // cells of the baseline this study did not run, in its order

  bool passed() const { return regressed.empty(); }
};

// The runs of a study.json, with the fields the gate compares (the others
// keep their defaults). Throws std::runtime_error naming the file and what is
// wrong: unreadable, not JSON, no "runs" list, a run without one of those
// fields or with a field of another type.
std::vector<StudyRunRecord> ReadBaselineRuns(const std::string& path);

// `study` against `baseline`. Throws std::invalid_argument for options that
// are not valid, or a cell that either lists twice.
RegressionReport CompareWithBaseline(const std::vector<StudyRunRecord>& baseline,
                                     const std::vector<StudyRunRecord>& study, const RegressionGateOptions& options);

// One regressed cell, as the study command writes it on stderr:
// "line S2 core seed 1: estimate RMSE 0.0400 m, baseline 0.0310 m (+29.0 %, more than +5.0 %)".
std::string RegressionText(const CellRegression& regression, double max_regression_pct);

// study.json's "regressions".
nlohmann::json ToJson(const RegressionReport& report);

// report.md's section "Regressions against the baseline".
std::string RegressionsMarkdown(const RegressionReport& report);

}  // namespace wb
