#include "study/study.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include "common/file_util.h"
#include "common/parallel_for.h"
#include "replay/metrics.h"
#include "replay/run_snapshot.h"
#include "golden/png_io.h"
#include "study/thesis_reference.h"
#include "robot_model/tracks.h"
#include "robot_model/whisker_configurations.h"
#include "slam/estimator.h"
#include "whiskerbench/version.h"

namespace wb {

namespace {

// Thesis section 3.4: the four tracks of phases 1 and 2 and of Table 4, in the
// order of its tables; the final test adds the random track (Table 6).
const std::vector<std::string> kThesisTracks = {"line", "u_shape", "circle", "eight"};
// Phase 2's configurations (Appendices 16-21) and the final test's (Table 4).
const std::vector<std::string> kThesisPhase2Configurations = {"S1", "S2", "N3", "S6"};
const char* const kThesisFinalConfiguration = "S2";
constexpr int kPhase2Configurations = 4;

struct Cell {
  std::string track;
  uint64_t seed = 0;
  std::string configuration;
  std::string estimator;
  size_t fault_case = 0;  // index into StudyPlan::fault_cases
  std::string fault_name = "none";
};

std::string RunFolder(const Cell& c) {
  std::string folder = "runs/" + c.track + "/" + c.configuration + "_" + c.estimator + "_seed" + std::to_string(c.seed);
  if (c.fault_name != "none") {
    folder += "_faults_";
    for (char ch : c.fault_name) folder += ch == ' ' ? '_' : ch;
  }
  return folder;
}

// The fault study's cases (docs/reliability.md): random whisker faults among
// the enabled whiskers, starting in the first minute, and a lost array.
constexpr int kFaultStudyLostArray = 3;  // a bottom array of S2
constexpr double kFaultStudyArrayLost_s = 10.0;
constexpr int kFaultStudyMasts = 8;

std::string Fixed(double value, int digits) {
  std::ostringstream out;
  out.setf(std::ios::fixed);
  out.precision(digits);
  out << value;
  return out.str();
}

std::string Pct(double value) { return (value >= 0 ? "+" : "") + Fixed(value, 1); }

// Mean of the per-seed values.
double Mean(const std::vector<double>& values) {
  double sum = 0.0;
  for (double v : values) sum += v;
  return values.empty() ? 0.0 : sum / static_cast<double>(values.size());
}

nlohmann::json RunRecord(const Cell& cell, int loops, const nlohmann::json& result) {
  nlohmann::json per_loop = nlohmann::json::array();
  for (const nlohmann::json& loop : result["per_loop"]) {
    const double odom = loop["odometry"]["rmse_m"];
    const double est = loop["estimate"]["rmse_m"];
    per_loop.push_back({{"loop", loop["loop"]},
                        {"odom_rmse_m", odom},
                        {"est_rmse_m", est},
                        {"odom_centralized_rmse_m", loop["odometry"]["centralized_rmse_m"]},
                        {"est_centralized_rmse_m", loop["estimate"]["centralized_rmse_m"]},
                        {"difference_pct", loop["difference_pct"]}});
  }
  const nlohmann::json& last = per_loop.back();
  int declared_faulty = 0;
  for (const nlohmann::json& w : result["sensor_faults"]["per_whisker"]) declared_faulty += !w["declared"].empty();
  return {{"track", cell.track},
          {"faults", cell.fault_name},
          {"whiskers_declared_faulty", declared_faulty},
          {"config", cell.configuration},
          {"estimator", cell.estimator},
          {"seed", cell.seed},
          {"loops", loops},
          {"odom_rmse_m", last["odom_rmse_m"]},
          {"est_rmse_m", last["est_rmse_m"]},
          {"difference_pct", last["difference_pct"]},
          {"odom_centralized_rmse_m", last["odom_centralized_rmse_m"]},
          {"est_centralized_rmse_m", last["est_centralized_rmse_m"]},
          {"centralized_difference_pct",
           ImprovementOverOdometryPercent(last["odom_centralized_rmse_m"], last["est_centralized_rmse_m"])},
          {"per_loop", per_loop},
          {"loop_closures",
           {{"accepted", result["loop_closures"]["accepted"]},
            {"rejected", result["loop_closures"]["rejected"]},
            {"false", result["loop_closures"]["false"]}}},
          {"tip_error_median_m", result["tip_error"]["median_m"]},
          {"map_points", result["map_points"]},
          {"dataset_sha256", result["dataset"]["sha256"]},
          {"run_dir", RunFolder(cell)}};
}

nlohmann::json RankingJson(const std::vector<RankedConfiguration>& ranked) {
  nlohmann::json out = nlohmann::json::array();
  for (const RankedConfiguration& r : ranked) {
    out.push_back({{"config", r.configuration},
                   {"difference_pct", r.difference_pct},
                   {"place", r.place},
                   {"average_difference_pct", r.average_difference_pct},
                   {"average_place", r.average_place}});
  }
  return out;
}

// The configurations ranked best in a previous phase's study.json, if any.
std::vector<std::string> BestOfPreviousPhase(const std::string& path, size_t count) {
  std::ifstream in(path);
  if (!in) return {};
  nlohmann::json previous;
  try {
    previous = nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    throw std::runtime_error("cannot read the previous phase's '" + path + "' at byte " + std::to_string(e.byte) +
                             ": " + e.what());
  }
  std::vector<std::string> best;
  for (const nlohmann::json& r : previous.value("ranking", nlohmann::json::array())) {
    if (best.size() < count) best.push_back(r.at("config").get<std::string>());
  }
  return best;
}

// What makes a replay's result reusable: the same recording, replay options
// and build of the program (any rebuild replays again).
nlohmann::json CellKey(const ReplayOptions& replay, const std::string& dataset_sha256) {
  nlohmann::json faults = nlohmann::json::array();
  for (const SensorFault& f : replay.faults.faults) {
    faults.push_back({SensorFaultKindName(f.kind), f.target, f.start_s, f.drift_per_s});
  }
  return {{"dataset_sha256", dataset_sha256},
          {"configuration", replay.configuration},
          {"estimator", replay.estimator},
          {"estimator_overrides", replay.estimator_parameters},
          {"map_voxel_size_m", replay.map_voxel_size_m},
          {"zeroing_frames", replay.zeroing_frames},
          {"contact_threshold_sigmas", replay.inverse.contact_threshold_sigmas},
          {"faults", faults},
          {"dropped_frame_fraction", replay.faults.dropped_frame_fraction},
          {"fault_seed", replay.faults.seed},
          {"detect_faults", replay.detect_faults},
          {"build_id", ProgramBuildId()}};
}

// The result.json of a completed replay with this key; cell.json is written
// only after every output of the run, so a killed study replays that cell again.
std::optional<nlohmann::json> CachedResult(const std::string& run_dir, const nlohmann::json& key) {
  std::ifstream cell(run_dir + "/cell.json");
  std::ifstream result(run_dir + "/result.json");
  if (!cell || !result) return std::nullopt;
  try {
    if (nlohmann::json::parse(cell) != key) return std::nullopt;
    return nlohmann::json::parse(result);
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;
  }
}

// ---- report ---------------------------------------------------------------

// The thesis's phase-1 (or phase-2) difference of a configuration on a track,
// as "pct (place)", or "n/a" where it published none.
std::string ThesisDifference(StudyPhase phase, bool centralized, const std::string& config,
                             const std::string& track) {
  const nlohmann::json& thesis = ThesisResults();
  if (phase == StudyPhase::kPhase1) {
    for (const nlohmann::json& row : thesis[centralized ? "phase1_centralized_difference" : "phase1_difference"]) {
      if (row["config"] == config && row.contains(track)) {
        return Pct(row[track]["difference_pct"]) + " (" + std::to_string(row[track]["place"].get<int>()) + ")";
      }
    }
  } else {
    for (const nlohmann::json& row : thesis[centralized ? "phase2_centralized_difference" : "phase2_difference"]) {
      if (row["config"] == config && row.contains(track + "_pct")) return Pct(row[track + "_pct"]);
    }
  }
  return "n/a";
}

std::string ThesisAverage(StudyPhase phase, bool centralized, const std::string& config) {
  const nlohmann::json& thesis = ThesisResults();
  if (phase == StudyPhase::kPhase1) {
    for (const nlohmann::json& row : thesis[centralized ? "phase1_centralized_difference" : "phase1_difference"]) {
      if (row["config"] == config) {
        return Pct(row["average_difference_pct"]) + " (" + Fixed(row["average_place"], 2) + ")";
      }
    }
  } else {
    for (const nlohmann::json& row : thesis[centralized ? "phase2_centralized_difference" : "phase2_difference"]) {
      if (row["config"] == config) return Pct(row["average_pct"]) + " (" + Fixed(row["average_place"], 2) + ")";
    }
  }
  return "n/a";
}

void RankingTable(std::ostringstream& md, const StudyPlan& plan, const std::vector<RankedConfiguration>& ranked,
                  bool centralized) {
  md << "| config |";
  for (const std::string& t : plan.tracks) md << " " << t << " | thesis " << t << " |";
  md << " average (place) | thesis average (place) |\n|---|";
  for (size_t i = 0; i < plan.tracks.size(); ++i) md << "---|---|";
  md << "---|---|\n";
  for (const RankedConfiguration& r : ranked) {
    md << "| " << r.configuration << " |";
    for (const std::string& t : plan.tracks) {
      md << " " << Pct(r.difference_pct.at(t)) << " (" << r.place.at(t) << ") | "
         << ThesisDifference(plan.phase, centralized, r.configuration, t) << " |";
    }
    md << " " << Pct(r.average_difference_pct) << " (" << Fixed(r.average_place, 2) << ") | "
       << ThesisAverage(plan.phase, centralized, r.configuration) << " |\n";
  }
}

// Thesis Tables 2 and 3: the mean difference of the configurations without
// (N) and with (S) side whiskers, per track.
void SideWhiskerTable(std::ostringstream& md, const StudyPlan& plan, const std::vector<RankedConfiguration>& ranked,
                      const nlohmann::json& thesis_table) {
  md << "| track | without side (N) | thesis | with side (S) | thesis |\n|---|---|---|---|---|\n";
  for (const std::string& t : plan.tracks) {
    std::vector<double> n, s;
    for (const RankedConfiguration& r : ranked) {
      (r.configuration[0] == 'S' ? s : n).push_back(r.difference_pct.at(t));
    }
    md << "| " << t << " | " << (n.empty() ? "n/a" : Pct(Mean(n))) << " | "
       << (thesis_table["without_side"].contains(t) ? Pct(thesis_table["without_side"][t]) : "n/a") << " | "
       << (s.empty() ? "n/a" : Pct(Mean(s))) << " | "
       << (thesis_table["with_side"].contains(t) ? Pct(thesis_table["with_side"][t]) : "n/a") << " |\n";
  }
}

// Every estimator on every track: mean final-loop RMSE over configurations and
// seeds, and in how many cells it beats odometry.
// In the fault study, of the healthy case only (the fault table has the others).
void EstimatorTable(std::ostringstream& md, const StudyPlan& plan, const nlohmann::json& runs) {
  const std::optional<std::string> faults =
      plan.phase == StudyPhase::kFaults ? std::optional<std::string>("none") : std::nullopt;
  md << "| track | estimator | mean odometry RMSE [m] | mean estimate RMSE [m] | mean difference [%] | cells better "
        "than odometry | loop closures accepted / rejected / false |\n|---|---|---|---|---|---|---|\n";
  for (const std::string& t : plan.tracks) {
    for (const std::string& e : plan.estimators) {
      const RunSummary r = SummariseRuns(runs, t, e, faults);
      md << "| " << t << " | " << e << " | " << Fixed(r.mean_odom_rmse_m, 3) << " | " << Fixed(r.mean_est_rmse_m, 3)
         << " | " << Pct(r.mean_difference_pct) << " | " << r.better_than_odometry << " of " << r.runs << " | "
         << r.accepted << " / " << r.rejected << " / " << r.false_accepted << " |\n";
    }
  }
}

// Appendices 2-9 (phase 1) / Table 4 (final): RMSE at the end of every loop.
void PerLoopTables(std::ostringstream& md, const StudyPlan& plan, const nlohmann::json& runs) {
  const nlohmann::json& thesis = ThesisResults();
  for (const std::string& t : plan.tracks) {
    md << "<details><summary>" << t << ": RMSE at the end of each loop</summary>\n\n| config | estimator | seed |";
    for (int k = 1; k <= plan.loops; ++k) md << " loop " << k << " odom / est [m] |";
    md << " thesis odom / slam, final loop [m] |\n|---|---|---|";
    for (int k = 0; k <= plan.loops; ++k) md << "---|";
    md << "\n";
    for (const nlohmann::json& run : runs) {
      if (run["track"] != t) continue;
      md << "| " << run["config"].get<std::string>() << " | " << run["estimator"].get<std::string>() << " | "
         << run["seed"].get<uint64_t>() << " |";
      for (const nlohmann::json& loop : run["per_loop"]) {
        md << " " << Fixed(loop["odom_rmse_m"], 3) << " / " << Fixed(loop["est_rmse_m"], 3) << " |";
      }
      for (size_t k = run["per_loop"].size(); k < static_cast<size_t>(plan.loops); ++k) md << " |";
      std::string reference = "n/a";
      for (const nlohmann::json& row : thesis["phase1_per_loop"]) {
        if (row["track"] == t && row["config"] == run["config"]) {
          const nlohmann::json& final_loop = row["loops"].back();
          reference = Fixed(final_loop["odom_rmse_m"], 3) + " / " + Fixed(final_loop["slam_rmse_m"], 3);
        }
      }
      md << " " << reference << " |\n";
    }
    md << "\n</details>\n\n";
  }
}

// Table 4 (S2, 5 loops) and Table 6 (random track) beside ours.
void FinalTables(std::ostringstream& md, const StudyPlan& plan, const nlohmann::json& runs) {
  const nlohmann::json& thesis = ThesisResults();
  for (const std::string& t : plan.tracks) {
    md << "### " << t << "\n\n| loop |";
    for (const std::string& config : plan.configurations) {
      for (const std::string& e : plan.estimators) md << " " << config << " " << e << " odom / est [m] (diff) |";
    }
    md << " thesis S2 odom / slam [m] (diff) |\n|---|";
    for (size_t i = 0; i < plan.configurations.size() * plan.estimators.size(); ++i) md << "---|";
    md << "---|\n";
    for (int k = 0; k < plan.loops; ++k) {
      md << "| " << k + 1 << " |";
      for (const std::string& config : plan.configurations) {
        for (const std::string& e : plan.estimators) {
          std::string cell = "n/a";
          for (const nlohmann::json& run : runs) {
            if (run["track"] == t && run["config"] == config && run["estimator"] == e &&
                static_cast<size_t>(k) < run["per_loop"].size()) {
              const nlohmann::json& loop = run["per_loop"][static_cast<size_t>(k)];
              cell = Fixed(loop["odom_rmse_m"], 3) + " / " + Fixed(loop["est_rmse_m"], 3) + " (" +
                     Pct(loop["difference_pct"]) + ")";
            }
          }
          md << " " << cell << " |";
        }
      }
      std::string reference = "n/a";
      const nlohmann::json& table4 = thesis["table4_final_S2_5_loops"];
      if (table4.contains(t) && static_cast<size_t>(k) < table4[t]["odom_m"].size()) {
        const size_t i = static_cast<size_t>(k);
        reference = Fixed(table4[t]["odom_m"][i], 3) + " / " + Fixed(table4[t]["slam_m"][i], 3) + " (" +
                    Pct(table4[t]["difference_pct"][i]) + ")";
      } else if (t == "random" && k + 1 == plan.loops) {
        const nlohmann::json& table6 = thesis["table6_random_track"];
        reference = Fixed(table6["odom_m"], 3) + " / " + Fixed(table6["slam_m"], 3) + " (" +
                    Pct(table6["difference_pct"]) + ", Table 6, whole run)";
      }
      md << " " << reference << " |\n";
    }
    md << "\n";
  }
}

// The configuration the pictures show: S2 (the thesis's final choice) where
// it runs, else the best ranked.
std::string FeaturedConfiguration(const StudyPlan& plan, const nlohmann::json& study) {
  for (const std::string& c : plan.configurations) {
    if (c == kThesisFinalConfiguration) return c;
  }
  if (study.contains("ranking") && !study["ranking"].empty()) return study["ranking"][0]["config"];
  return plan.configurations.front();
}

const nlohmann::json* FindRun(const nlohmann::json& runs, const std::string& track, const std::string& config,
                              const std::string& estimator, uint64_t seed) {
  for (const nlohmann::json& run : runs) {
    if (run["track"] == track && run["config"] == config && run["estimator"] == estimator && run["seed"] == seed &&
        run["faults"] == "none") {
      return &run;
    }
  }
  return nullptr;
}

// Per track: the snapshot of the ranking estimator's run of the featured
// configuration (first seed), and its error per loop beside odometry, the
// other estimators and, in the final test, the thesis's Table 4.
void RenderPictures(const StudyPlan& plan, const nlohmann::json& study, const std::string& phase_dir) {
  static const Rgb8 kPalette[] = {{0, 114, 189}, {217, 83, 25}, {119, 172, 48}, {126, 47, 142}};
  const std::string config = FeaturedConfiguration(plan, study);
  const uint64_t seed = plan.seeds.front();
  MakeDirectories(phase_dir + "/snapshots");
  MakeDirectories(phase_dir + "/charts");
  for (const std::string& track : plan.tracks) {
    const nlohmann::json* featured = FindRun(study["runs"], track, config, plan.ranking_estimator, seed);
    RenderRunSnapshot(phase_dir + "/" + (*featured)["run_dir"].get<std::string>(), SnapshotOptions{},
                      phase_dir + "/snapshots/" + track + ".png");
    std::vector<ChartSeries> series(1);
    series[0].label = "odometry";
    series[0].rgb = {kOdometryRgb[0], kOdometryRgb[1], kOdometryRgb[2]};
    for (const nlohmann::json& loop : (*featured)["per_loop"]) series[0].rmse_m.push_back(loop["odom_rmse_m"]);
    size_t colour = 0;
    for (const std::string& e : plan.estimators) {
      if (e == "odometry") continue;
      const nlohmann::json* run = FindRun(study["runs"], track, config, e, seed);
      ChartSeries s;
      s.label = e;
      s.rgb = kPalette[colour++ % 4];
      for (const nlohmann::json& loop : (*run)["per_loop"]) s.rmse_m.push_back(loop["est_rmse_m"]);
      series.push_back(s);
    }
    const nlohmann::json& table4 = ThesisResults()["table4_final_S2_5_loops"];
    if (plan.phase == StudyPhase::kFinal && config == kThesisFinalConfiguration && table4.contains(track)) {
      ChartSeries thesis;
      thesis.label = "thesis SLAM (Table 4)";
      thesis.rgb = {150, 150, 150};
      for (size_t k = 0; k < static_cast<size_t>(plan.loops); ++k) {
        thesis.rmse_m.push_back(k < table4[track]["slam_m"].size() ? table4[track]["slam_m"][k].get<double>()
                                                                   : std::nan(""));
      }
      series.push_back(thesis);
    }
    ChartOptions chart;
    chart.title = track + ", " + config + ": RMSE at the end of each loop";
    WritePng(phase_dir + "/charts/" + track + ".png", RenderLoopErrorChart(series, chart));
  }
}

void PicturesMarkdown(std::ostringstream& md, const StudyPlan& plan, const nlohmann::json& study) {
  md << "\n## Pictures: " << FeaturedConfiguration(plan, study) << ", " << plan.ranking_estimator << ", seed "
     << plan.seeds.front() << "\n\nMap coloured by height (low red/orange, high green/blue), ground truth black, "
     << "odometry purple, estimate blue; 1 m grid. Beside it the RMSE at the end of each loop.\n\n";
  for (const std::string& track : plan.tracks) {
    md << "![" << track << " snapshot](snapshots/" << track << ".png)\n![" << track << " error per loop](charts/"
       << track << ".png)\n\n";
  }
}

// The fault study: per track and fault case, every estimator's final-loop
// RMSE against odometry and how many whiskers the monitor declared faulty.
void FaultTable(std::ostringstream& md, const StudyPlan& plan, const nlohmann::json& runs) {
  md << "Faults start at seeded times in the first minute: unit faults (kinds cycle frozen, zero, saturated, "
        "drift) are injected at replay, the array is lost at 10 s, and the masts (broken and stuck in turn) are "
        "simulated into a recording of their own, so their odometry differs from the healthy run's. The monitor "
        "excludes what it finds; a broken or stuck mast reads plausibly and is not found (docs/reliability.md).\n\n";
  for (const FaultCase& fault_case : plan.fault_cases) {
    if (!fault_case.mast_faults.empty()) md << "- " << fault_case.name << ": `" << fault_case.mast_faults << "`\n";
    if (!fault_case.replay_faults.empty()) {
      md << "- " << fault_case.name << ": `" << SensorFaultPlanSpec(fault_case.replay_faults) << "`\n";
    }
  }
  md << "\n";
  md << "| track | faults | estimator | odometry RMSE [m] | estimate RMSE [m] | difference [%] | whiskers declared "
        "faulty |\n|---|---|---|---|---|---|---|\n";
  for (const std::string& t : plan.tracks) {
    for (const FaultCase& fault_case : plan.fault_cases) {
      for (const std::string& e : plan.estimators) {
        for (const nlohmann::json& run : runs) {
          if (run["track"] != t || run["faults"] != fault_case.name || run["estimator"] != e) continue;
          md << "| " << t << " | " << fault_case.name << " | " << e << " | " << Fixed(run["odom_rmse_m"], 3) << " | "
             << Fixed(run["est_rmse_m"], 3) << " | " << Pct(run["difference_pct"]) << " | "
             << run["whiskers_declared_faulty"].get<int>() << " |\n";
        }
      }
    }
  }
}

std::string JoinNames(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

std::string ReportMarkdown(const StudyPlan& plan, const nlohmann::json& study, bool pictures) {
  const nlohmann::json& runs = study["runs"];
  std::ostringstream md;
  md << "# whiskerbench study: " << StudyPhaseName(plan.phase) << "\n\n";
  md << "whiskerbench " << WHISKERBENCH_VERSION << "; " << plan.tracks.size() << " track(s) x "
     << plan.configurations.size() << " configuration(s) x " << plan.estimators.size() << " estimator(s) x "
     << plan.seeds.size() << " seed(s), " << plan.loops << " loop(s) each; " << runs.size() << " replays.\n\n";
  md << "- Tracks: " << JoinNames(plan.tracks) << "\n- Configurations: " << JoinNames(plan.configurations) << " ("
     << plan.configurations_source << ")\n- Estimators: " << JoinNames(plan.estimators)
     << "; configurations are ranked by **" << plan.ranking_estimator << "**\n- Seeds:";
  for (uint64_t s : plan.seeds) md << " " << s;
  md << "\n\nDifference = (odometry RMSE - estimate RMSE) / odometry RMSE at the end of the final loop (thesis "
        "section 4.1.1); positive is better than odometry. Thesis figures are its published ones "
        "(shared/seeds/001), for comparison only: its datasets are not ours.\n\n";
  md << "| dataset | track | seed | sha256 |\n|---|---|---|---|\n";
  for (const nlohmann::json& d : study["datasets"]) {
    md << "| `" << d["file"].get<std::string>() << "` | " << d["track"].get<std::string>() << " | "
       << d["seed"].get<uint64_t>() << " | `" << d["sha256"].get<std::string>().substr(0, 16) << "...` |\n";
  }
  md << "\n## Estimators on each track" << (plan.phase == StudyPhase::kFaults ? " (no faults)" : "") << "\n\n";
  EstimatorTable(md, plan, runs);
  if (plan.ranking_estimator == "odometry") {
    md << "\nOnly odometry ran, so every difference is 0 % by definition and the ranking below is the "
          "configuration order. Run with `--estimators odometry,thesis,core` to rank SLAM.\n";
  }
  if (plan.phase == StudyPhase::kFaults) {
    md << "\n## Sensor faults: final-loop RMSE per case\n\n";
    FaultTable(md, plan, runs);
    if (pictures) PicturesMarkdown(md, plan, study);
    return md.str();
  }
  if (plan.phase == StudyPhase::kFinal) {
    md << "\n## Final test: RMSE at the end of each loop (thesis Table 4, Table 6)\n\n";
    FinalTables(md, plan, runs);
    if (pictures) PicturesMarkdown(md, plan, study);
    return md.str();
  }
  const std::vector<RankedConfiguration> ranked = RankConfigurations(plan, runs, plan.ranking_estimator, "difference_pct");
  const std::vector<RankedConfiguration> ranked_central =
      RankConfigurations(plan, runs, plan.ranking_estimator, "centralized_difference_pct");
  const bool phase1 = plan.phase == StudyPhase::kPhase1;
  md << "\n## Difference to odometry per configuration, " << plan.ranking_estimator << " (place)"
     << (phase1 ? " (thesis Appendices 10-11)" : " (thesis Appendices 16-21), mean over seeds") << "\n\n";
  RankingTable(md, plan, ranked, false);
  md << "\n## Centralized difference (place)" << (phase1 ? " (thesis Appendices 12-13)" : "") << "\n\n";
  RankingTable(md, plan, ranked_central, true);
  if (phase1) {
    md << "\n## Without and with side whiskers (thesis Table 2)\n\n";
    SideWhiskerTable(md, plan, ranked, ThesisResults()["table2_difference_pct"]);
    md << "\n## Without and with side whiskers, centralized (thesis Table 3)\n\n";
    SideWhiskerTable(md, plan, ranked_central, ThesisResults()["table3_centralized_difference_pct"]);
  }
  if (pictures) PicturesMarkdown(md, plan, study);
  if (phase1) {
    md << "\n## Per loop (thesis Appendices 2-9)\n\n";
    PerLoopTables(md, plan, runs);
  }
  return md.str();
}

// The recording of one (track, seed, mast faults) of a study: the one place
// its key is built, for planning and for looking it up when replaying.
DatasetKey StudyDataset(const StudyOptions& options, const std::string& track, int loops, uint64_t seed,
                        const std::string& mast_faults) {
  return {track, loops, seed, mast_faults, "", options.per_axis_hinge};
}

}  // namespace

StudyPhase ParseStudyPhase(const std::string& text) {
  if (text == "1") return StudyPhase::kPhase1;
  if (text == "2") return StudyPhase::kPhase2;
  if (text == "final") return StudyPhase::kFinal;
  if (text == "faults") return StudyPhase::kFaults;
  throw std::invalid_argument("unknown study phase '" + text + "': expected 1, 2, final or faults");
}

std::string StudyPhaseName(StudyPhase phase) {
  switch (phase) {
    case StudyPhase::kPhase1: return "phase1";
    case StudyPhase::kPhase2: return "phase2";
    case StudyPhase::kFinal: return "final";
    case StudyPhase::kFaults: return "faults";
  }
  throw std::logic_error("unknown study phase");
}

bool DatasetKey::operator<(const DatasetKey& other) const {
  return std::tie(track, loops, seed, mast_faults, place, per_axis_hinge) <
         std::tie(other.track, other.loops, other.seed, other.mast_faults, other.place, other.per_axis_hinge);
}

std::string DatasetFileName(const DatasetKey& key) {
  if (!key.place.empty()) return "spin_" + key.place + "_seed" + std::to_string(key.seed) + ".mcap";
  std::string name = key.track + "_" + std::to_string(key.loops) + "loops_seed" + std::to_string(key.seed);
  if (!key.mast_faults.empty()) {
    // The spec itself is too long for a file name; it is in the recording and in study.json.
    const size_t faults = 1 + static_cast<size_t>(std::count(key.mast_faults.begin(), key.mast_faults.end(), ','));
    name += "_" + std::to_string(faults) + "masts_" + Sha256OfString(key.mast_faults).substr(0, 10);
  }
  if (key.per_axis_hinge) name += "_per_axis";
  return name + ".mcap";
}

StudyPlan PlanStudy(const StudyOptions& options) {
  StudyPlan plan;
  plan.phase = options.phase;
  const bool final_test = options.phase == StudyPhase::kFinal;
  plan.tracks = options.tracks;
  if (plan.tracks.empty()) {
    plan.tracks = kThesisTracks;
    if (final_test) plan.tracks.push_back("random");
  }
  const std::vector<std::string>& known_tracks = TrackNames();
  for (const std::string& t : plan.tracks) {
    if (std::find(known_tracks.begin(), known_tracks.end(), t) == known_tracks.end() || t == "spin") {
      throw std::invalid_argument("unknown study track '" + t + "': expected line, u_shape, circle, eight, random");
    }
  }

  plan.configurations = options.configurations;
  plan.configurations_source = "as given";
  if (plan.configurations.empty()) {
    if (options.phase == StudyPhase::kPhase1) {
      plan.configurations = ThesisConfigurationNames();
      plan.configurations_source = "all 16 of thesis section 3.2.2";
    } else if (options.phase == StudyPhase::kFaults) {
      plan.configurations = {kThesisFinalConfiguration};
      plan.configurations_source = "the thesis's final configuration";
    } else if (options.phase == StudyPhase::kPhase2) {
      const std::string previous = options.output_dir + "/phase1/study.json";
      plan.configurations = BestOfPreviousPhase(previous, kPhase2Configurations);
      plan.configurations_source = "the best " + std::to_string(kPhase2Configurations) + " of " + previous;
      if (plan.configurations.empty()) {
        plan.configurations = kThesisPhase2Configurations;
        plan.configurations_source = "the thesis's phase-2 choice; no " + previous + " yet";
      }
    } else {
      const std::string previous = options.output_dir + "/phase2/study.json";
      plan.configurations = BestOfPreviousPhase(previous, 1);
      plan.configurations_source = "the best of " + previous;
      if (plan.configurations.empty()) {
        plan.configurations = {kThesisFinalConfiguration};
        plan.configurations_source = "the thesis's final choice; no " + previous + " yet";
      }
    }
  }
  std::set<std::string> seen;
  for (const std::string& c : plan.configurations) {
    ParseWhiskerConfiguration(c);  // throws with the reason for a bad one
    if (!seen.insert(c).second) throw std::invalid_argument("configuration '" + c + "' is listed twice");
  }

  if (options.estimators.empty()) throw std::invalid_argument("the study needs at least one estimator");
  seen.clear();
  for (const std::string& e : options.estimators) {
    MakeEstimator(e, options.replay.map_voxel_size_m, e == "odometry" ? nlohmann::json::object()
                                                                      : options.replay.estimator_parameters);
    if (!seen.insert(e).second) throw std::invalid_argument("estimator '" + e + "' is listed twice");
  }
  plan.estimators = options.estimators;
  plan.ranking_estimator = plan.estimators.back();
  for (const char* preferred : {"thesis", "core"}) {
    if (seen.count(preferred)) plan.ranking_estimator = preferred;
  }

  plan.loops = options.loops != 0 ? options.loops : (final_test ? 5 : 3);
  if (plan.loops < 1 || plan.loops > 20) throw std::invalid_argument("loops must be 1..20");
  const int seeds = options.seeds != 0 ? options.seeds : (options.phase == StudyPhase::kPhase2 ? 5 : 1);
  if (seeds < 1 || seeds > 100) throw std::invalid_argument("seeds must be 1..100");
  if (options.jobs < 1) throw std::invalid_argument("jobs must be at least 1");
  for (int i = 0; i < seeds; ++i) plan.seeds.push_back(options.seed + static_cast<uint64_t>(i));
  for (const std::string& t : plan.tracks) {
    for (uint64_t s : plan.seeds) plan.datasets.push_back(StudyDataset(options, t, plan.loops, s, ""));
  }
  plan.fault_cases.push_back({"none", SensorFaultPlan{}, ""});
  if (options.phase == StudyPhase::kFaults) {
    if (plan.configurations.size() != 1) throw std::invalid_argument("the fault study runs one configuration");
    const std::vector<int> enabled = EnabledWhiskers(ParseWhiskerConfiguration(plan.configurations.front()));
    for (int count : {4, 8, 16}) {
      if (static_cast<size_t>(count) > enabled.size()) continue;
      plan.fault_cases.push_back({std::to_string(count) + " whiskers",
                                  MakeRandomSensorFaultPlan(options.seed, count, enabled, kRandomFaultEarliest_s,
                                                            kRandomFaultLatest_s),
                                  ""});
    }
    SensorFaultPlan array_lost;
    array_lost.faults.push_back({SensorFaultKind::kArrayLost, kFaultStudyLostArray, kFaultStudyArrayLost_s});
    plan.fault_cases.push_back({"array " + std::to_string(kFaultStudyLostArray) + " lost", array_lost, ""});
    if (enabled.size() >= static_cast<size_t>(kFaultStudyMasts)) {
      const SensorFaultPlan masts =
          MakeRandomSensorFaultPlan(options.seed, kFaultStudyMasts, enabled, kRandomFaultEarliest_s,
                                    kRandomFaultLatest_s, {SensorFaultKind::kBrokenMast, SensorFaultKind::kStuckMast});
      plan.fault_cases.push_back({std::to_string(kFaultStudyMasts) + " masts", SensorFaultPlan{},
                                  SensorFaultPlanSpec(masts)});
      for (const std::string& t : plan.tracks) {
        for (uint64_t s : plan.seeds) {
          plan.datasets.push_back(StudyDataset(options, t, plan.loops, s, plan.fault_cases.back().mast_faults));
        }
      }
    }
  }
  return plan;
}

RunSummary SummariseRuns(const nlohmann::json& runs, const std::string& track, const std::string& estimator,
                         const std::optional<std::string>& faults) {
  RunSummary r;
  std::vector<double> odom, est, diff;
  for (const nlohmann::json& run : runs) {
    if (run["track"] != track || run["estimator"] != estimator || (faults && run["faults"] != *faults)) continue;
    odom.push_back(run["odom_rmse_m"]);
    est.push_back(run["est_rmse_m"]);
    diff.push_back(run["difference_pct"]);
    ++r.runs;
    if (run["est_rmse_m"].get<double>() < run["odom_rmse_m"].get<double>()) ++r.better_than_odometry;
    r.accepted += run["loop_closures"]["accepted"].get<int>();
    r.rejected += run["loop_closures"]["rejected"].get<int>();
    r.false_accepted += run["loop_closures"]["false"].get<int>();
  }
  r.mean_odom_rmse_m = Mean(odom);
  r.mean_est_rmse_m = Mean(est);
  r.mean_difference_pct = Mean(diff);
  return r;
}

std::vector<RankedConfiguration> RankConfigurations(const StudyPlan& plan, const nlohmann::json& runs,
                                                    const std::string& estimator, const std::string& field) {
  std::vector<RankedConfiguration> ranked;
  for (const std::string& config : plan.configurations) {
    RankedConfiguration r;
    r.configuration = config;
    for (const std::string& track : plan.tracks) {
      std::vector<double> values;
      for (const nlohmann::json& run : runs) {
        if (run["track"] == track && run["config"] == config && run["estimator"] == estimator) {
          values.push_back(run[field].get<double>());
        }
      }
      r.difference_pct[track] = Mean(values);
    }
    ranked.push_back(r);
  }
  for (const std::string& track : plan.tracks) {
    std::vector<size_t> order(ranked.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
      return ranked[a].difference_pct[track] > ranked[b].difference_pct[track];
    });
    for (size_t p = 0; p < order.size(); ++p) ranked[order[p]].place[track] = static_cast<int>(p) + 1;
  }
  for (RankedConfiguration& r : ranked) {
    double pct = 0.0, place = 0.0;
    for (const std::string& track : plan.tracks) {
      pct += r.difference_pct[track];
      place += r.place[track];
    }
    r.average_difference_pct = pct / static_cast<double>(plan.tracks.size());
    r.average_place = place / static_cast<double>(plan.tracks.size());
  }
  std::stable_sort(ranked.begin(), ranked.end(), [](const RankedConfiguration& a, const RankedConfiguration& b) {
    if (a.average_place != b.average_place) return a.average_place < b.average_place;
    return a.average_difference_pct > b.average_difference_pct;
  });
  return ranked;
}

nlohmann::json RunStudy(const StudyOptions& options, const StudyPlan& plan,
                        const std::map<DatasetKey, std::string>& dataset_paths,
                        const std::function<void(int, int, int)>& on_progress) {
  const std::string phase_dir = options.output_dir + "/" + StudyPhaseName(plan.phase);
  for (const DatasetKey& key : plan.datasets) {
    if (!dataset_paths.count(key)) throw std::invalid_argument("no dataset recorded for " + DatasetFileName(key));
  }
  std::vector<Cell> cells;
  for (const std::string& t : plan.tracks) {
    for (uint64_t s : plan.seeds) {
      for (const std::string& c : plan.configurations) {
        for (size_t f = 0; f < plan.fault_cases.size(); ++f) {
          for (const std::string& e : plan.estimators) cells.push_back({t, s, c, e, f, plan.fault_cases[f].name});
        }
      }
    }
  }
  std::map<DatasetKey, std::string> dataset_sha256;
  for (const DatasetKey& key : plan.datasets) dataset_sha256[key] = Sha256OfFile(dataset_paths.at(key));
  MakeDirectories(phase_dir + "/runs");
  for (const std::string& t : plan.tracks) MakeDirectories(phase_dir + "/runs/" + t);

  // Results land in their cell's slot, so study.json is the same whatever the number of jobs.
  std::vector<nlohmann::json> results(cells.size());
  std::mutex mutex;
  int done = 0, reused = 0;
  internal::ParallelFor(cells.size(), options.jobs, [&](size_t i) {
    const Cell& cell = cells[i];
    ReplayOptions replay = options.replay;
    replay.configuration = cell.configuration;
    replay.estimator = cell.estimator;
    if (cell.estimator == "odometry") replay.estimator_parameters = nlohmann::json::object();
    const FaultCase& fault_case = plan.fault_cases[cell.fault_case];
    replay.faults = fault_case.replay_faults;
    const DatasetKey key = StudyDataset(options, cell.track, plan.loops, cell.seed, fault_case.mast_faults);
    const std::string run_dir = phase_dir + "/" + RunFolder(cell);
    const nlohmann::json cell_key = CellKey(replay, dataset_sha256.at(key));
    bool cached = false;
    const std::optional<nlohmann::json> previous =
        options.reuse_results ? CachedResult(run_dir, cell_key) : std::nullopt;
    if (previous) {
      results[i] = RunRecord(cell, plan.loops, *previous);
      cached = true;
    } else {
      const ReplayResult result = RunReplay(dataset_paths.at(key), replay, run_dir);
      results[i] = RunRecord(cell, plan.loops, ToJson(result.run));
      WriteFileAtomically(run_dir + "/cell.json", cell_key.dump(2) + "\n");
    }
    std::lock_guard<std::mutex> lock(mutex);
    ++done;
    reused += cached;
    if (on_progress) on_progress(done, static_cast<int>(cells.size()), reused);
  });

  nlohmann::json study;
  study["whiskerbench_version"] = WHISKERBENCH_VERSION;
  study["phase"] = StudyPhaseName(plan.phase);
  study["loops"] = plan.loops;
  study["seeds"] = plan.seeds;
  study["tracks"] = plan.tracks;
  study["configurations"] = plan.configurations;
  study["configurations_source"] = plan.configurations_source;
  study["estimators"] = plan.estimators;
  study["ranking_estimator"] = plan.ranking_estimator;
  study["estimator_parameters"] = options.replay.estimator_parameters;
  study["fault_cases"] = nlohmann::json::array();
  for (const FaultCase& fault_case : plan.fault_cases) study["fault_cases"].push_back(fault_case.name);
  study["datasets"] = nlohmann::json::array();
  for (const DatasetKey& key : plan.datasets) {
    study["datasets"].push_back({{"file", DatasetFileName(key)},
                                 {"track", key.track},
                                 {"loops", key.loops},
                                 {"seed", key.seed},
                                 {"mast_faults", key.mast_faults},
                                 {"per_axis_hinge", key.per_axis_hinge},
                                 {"sha256", dataset_sha256.at(key)}});
  }
  study["runs"] = results;
  if (plan.phase == StudyPhase::kPhase1 || plan.phase == StudyPhase::kPhase2) {
    study["ranking"] = RankingJson(RankConfigurations(plan, study["runs"], plan.ranking_estimator, "difference_pct"));
  }
  WriteFileAtomically(phase_dir + "/study.json", study.dump(2) + "\n");
  if (options.render) RenderPictures(plan, study, phase_dir);
  WriteFileAtomically(phase_dir + "/report.md", ReportMarkdown(plan, study, options.render));
  return study;
}

}  // namespace wb
