// A study against an earlier study.json (study/regression_gate.h): a cell
// regresses when its estimate RMSE grew by more than the allowed percent or
// its false loop closures grew; cells in one study only are listed, not failed.

#include "study/regression_gate.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "study/study_record.h"
#include "tests/common/broken_rule.h"
#include "tests/common/per_test_directory.h"

namespace wb {
namespace {

StudyRunRecord Cell(const std::string& config, double est_rmse_m, int closures_false = 0,
                   const std::string& faults = "none") {
  StudyRunRecord r;
  r.track = "line";
  r.seed = 1;
  r.config = config;
  r.estimator = "core";
  r.faults = faults;
  r.est_rmse_m = est_rmse_m;
  r.closures_false = closures_false;
  return r;
}

RegressionGateOptions Allowing(double pct) {
  RegressionGateOptions options;
  options.baseline_path = "old/study.json";
  options.max_regression_pct = pct;
  return options;
}

const std::vector<StudyRunRecord> kBaseline = {Cell("S2", 0.100), Cell("N3", 0.200, 1)};

TEST(RegressionGate, AnIdenticalStudyPassesEvenWithNothingAllowed) {
  const RegressionReport report = CompareWithBaseline(kBaseline, kBaseline, Allowing(0.0));
  EXPECT_TRUE(report.passed());
  EXPECT_EQ(report.cells_compared, 2u);
  EXPECT_TRUE(report.not_in_baseline.empty());
  EXPECT_TRUE(report.not_in_study.empty());
}

TEST(RegressionGate, ACellWhoseRmseGrewByMoreThanTheAllowedPercentRegresses) {
  const RegressionReport report =
      CompareWithBaseline(kBaseline, {Cell("S2", 0.106), Cell("N3", 0.200, 1)}, Allowing(5.0));
  ASSERT_EQ(report.regressed.size(), 1u);
  const CellRegression& r = report.regressed[0];
  EXPECT_EQ(CellName(r.cell), "line S2 core seed 1");
  EXPECT_EQ(r.baseline_est_rmse_m, 0.100);
  EXPECT_EQ(r.est_rmse_m, 0.106);
  EXPECT_NEAR(r.est_rmse_change_pct, 6.0, 1e-12);
  EXPECT_TRUE(r.rmse_regressed);
  EXPECT_FALSE(r.closures_regressed);
  EXPECT_FALSE(report.passed());
}

TEST(RegressionGate, GrowthWithinTheAllowedPercentOrABetterRmsePasses) {
  EXPECT_TRUE(CompareWithBaseline(kBaseline, {Cell("S2", 0.104), Cell("N3", 0.100, 1)}, Allowing(5.0)).passed());
}

TEST(RegressionGate, MoreFalseLoopClosuresRegressEvenWithABetterRmse) {
  const RegressionReport report =
      CompareWithBaseline(kBaseline, {Cell("S2", 0.100), Cell("N3", 0.150, 2)}, Allowing(5.0));
  ASSERT_EQ(report.regressed.size(), 1u);
  EXPECT_EQ(report.regressed[0].cell.config, "N3");
  EXPECT_TRUE(report.regressed[0].closures_regressed);
  EXPECT_FALSE(report.regressed[0].rmse_regressed);
  EXPECT_TRUE(CompareWithBaseline(kBaseline, {Cell("S2", 0.100), Cell("N3", 0.200, 0)}, Allowing(0.0)).passed());
}

TEST(RegressionGate, AnRmseThatIsNotANumberRegresses) {
  EXPECT_FALSE(CompareWithBaseline(kBaseline, {Cell("S2", std::nan("")), Cell("N3", 0.2, 1)}, Allowing(5.0)).passed());
}

TEST(RegressionGate, CellsInOnlyOneStudyAreListedButAreNoRegression) {
  // N3 with faults is another cell than N3 without: the fault case is part of the match.
  const RegressionReport report =
      CompareWithBaseline(kBaseline, {Cell("S2", 0.100), Cell("N3", 0.900, 9, "4 whiskers")}, Allowing(0.0));
  EXPECT_TRUE(report.passed());
  EXPECT_EQ(report.cells_compared, 1u);
  ASSERT_EQ(report.not_in_baseline.size(), 1u);
  EXPECT_EQ(CellName(report.not_in_baseline[0]), "line N3 core seed 1, faults 4 whiskers");
  ASSERT_EQ(report.not_in_study.size(), 1u);
  EXPECT_EQ(CellName(report.not_in_study[0]), "line N3 core seed 1");
}

TEST(RegressionGate, ACellListedTwiceIsRefused) {
  const std::vector<StudyRunRecord> twice = {Cell("S2", 0.1), Cell("S2", 0.2)};
  EXPECT_EQ(InvalidArgumentOf([&] { CompareWithBaseline(twice, kBaseline, Allowing(0.0)); }),
            "the baseline lists line S2 core seed 1 twice; expected each cell once");
}

INSTANTIATE_TEST_SUITE_P(
    RegressionGateOptions, RuleTest,
    testing::Values(Broken<RegressionGateOptions>("TheAllowedRegressionIsNotNegative",
                                                  [](RegressionGateOptions* o) { o->max_regression_pct = -1.0; },
                                                  "max_regression_pct must be a finite number >= 0, got -1"),
                    Broken<RegressionGateOptions>("TheAllowedRegressionIsFinite",
                                                  [](RegressionGateOptions* o) { o->max_regression_pct = INFINITY; },
                                                  "max_regression_pct must be a finite number >= 0, got inf")),
    RuleName);

TEST(RegressionGate, TheTextOfARegressedCellNamesItAndBothValues) {
  const RegressionReport report =
      CompareWithBaseline(kBaseline, {Cell("S2", 0.106), Cell("N3", 0.300, 3)}, Allowing(5.0));
  ASSERT_EQ(report.regressed.size(), 2u);
  EXPECT_EQ(RegressionText(report.regressed[0], 5.0),
            "line S2 core seed 1: estimate RMSE 0.106000 m, baseline 0.100000 m (+6.0 %, allowed +5.0 %)");
  EXPECT_EQ(RegressionText(report.regressed[1], 5.0),
            "line N3 core seed 1: estimate RMSE 0.300000 m, baseline 0.200000 m (+50.0 %, allowed +5.0 %); false "
            "loop closures 3, baseline 1");
}

TEST(RegressionGate, StudyJsonListsTheRegressedCellsWithBothValuesAndTheCellsInOneStudyOnly) {
  const nlohmann::json j = ToJson(CompareWithBaseline(kBaseline, {Cell("S2", 0.106), Cell("S8", 0.1)}, Allowing(5.0)));
  EXPECT_EQ(j["baseline"], "old/study.json");
  EXPECT_EQ(j["max_regression_pct"], 5.0);
  EXPECT_EQ(j["cells_compared"], 1);
  EXPECT_EQ(j["passed"], false);
  ASSERT_EQ(j["regressed"].size(), 1u);
  const nlohmann::json& r = j["regressed"][0];
  EXPECT_EQ(r["config"], "S2");
  EXPECT_EQ(r["track"], "line");
  EXPECT_EQ(r["seed"], 1);
  EXPECT_EQ(r["estimator"], "core");
  EXPECT_EQ(r["faults"], "none");
  EXPECT_EQ(r["baseline_est_rmse_m"], 0.100);
  EXPECT_EQ(r["est_rmse_m"], 0.106);
  EXPECT_EQ(r["rmse_regressed"], true);
  EXPECT_EQ(r["closures_regressed"], false);
  EXPECT_EQ(j["not_in_baseline"][0]["config"], "S8");
  EXPECT_EQ(j["not_in_study"][0]["config"], "N3");
}

TEST(RegressionGate, TheReportMarksEachRegressedCellInItsOwnSection) {
  const std::string md =
      RegressionsMarkdown(CompareWithBaseline(kBaseline, {Cell("S2", 0.106), Cell("S8", 0.1)}, Allowing(5.0)));
  EXPECT_NE(md.find("## Regressions against the baseline\n\nBaseline `old/study.json`: 1 cell(s) in both studies"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("**1 cell(s) regressed:**"), std::string::npos) << md;
  EXPECT_NE(md.find("| line | 1 | S2 | core | none | 0.106000 | 0.100000 | +6.0 | 0 | 0 | RMSE |\n"), std::string::npos)
      << md;
  EXPECT_NE(md.find("Not in the baseline (no regression): line S8 core seed 1.\n"), std::string::npos) << md;
  EXPECT_NE(md.find("In the baseline only, not run here (no regression): line N3 core seed 1.\n"), std::string::npos)
      << md;
  EXPECT_NE(RegressionsMarkdown(CompareWithBaseline(kBaseline, kBaseline, Allowing(0.0))).find("No cell regressed.\n"),
            std::string::npos);
}

class BaselineFile : public PerTestDirectoryTest {
 protected:
  std::string Write(const std::string& text) {
    const std::string path = (dir_ / "study.json").string();
    std::ofstream(path) << text;
    return path;
  }
};

TEST_F(BaselineFile, TheRunsOfAStudyJsonAreReadWithTheFieldsTheGateCompares) {
  nlohmann::json study = {{"phase", "phase1"}, {"runs", {ToJson(Cell("S2", 0.1, 2, "4 whiskers"))}}};
  const std::vector<StudyRunRecord> runs = ReadBaselineRuns(Write(study.dump()));
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_EQ(CellName(CellIdOf(runs[0])), "line S2 core seed 1, faults 4 whiskers");
  EXPECT_EQ(runs[0].est_rmse_m, 0.1);
  EXPECT_EQ(runs[0].closures_false, 2);
}

TEST_F(BaselineFile, AFileThatIsNotAStudyJsonIsRefusedNamingWhatIsWrong) {
  const auto error = [&](const std::string& text) {
    const std::string path = Write(text);
    try {
      ReadBaselineRuns(path);
    } catch (const std::runtime_error& e) {
      const std::string what = e.what();
      return what.substr(0, what.find(path)) + "<path>" + what.substr(what.find(path) + path.size());
    }
    return std::string("no throw");
  };
  EXPECT_EQ(error("{\"runs\": ["), "baseline '<path>': not valid JSON at byte 11");  // where the text ends
  EXPECT_EQ(error("{\"per_loop\": []}"),
            "baseline '<path>': no \"runs\" list; expected the study.json of whiskerbench study");
  nlohmann::json run = ToJson(Cell("S2", 0.1));
  run.erase("est_rmse_m");
  EXPECT_EQ(error(nlohmann::json({{"runs", {ToJson(Cell("N3", 0.1)), run}}}).dump()),
            "baseline '<path>': runs[1] has no \"est_rmse_m\"; expected a run record of whiskerbench study's "
            "study.json");
  run = ToJson(Cell("S2", 0.1));
  run["seed"] = "one";
  EXPECT_EQ(error(nlohmann::json({{"runs", {run}}}).dump()),
            "baseline '<path>': runs[0].seed is \"one\"; expected a whole number >= 0");
  run = ToJson(Cell("S2", 0.1));
  run["loop_closures"]["false"] = 1.5;
  EXPECT_EQ(error(nlohmann::json({{"runs", {run}}}).dump()),
            "baseline '<path>': runs[0].loop_closures.false is 1.5; expected a whole number");
}

}  // namespace
}  // namespace wb
