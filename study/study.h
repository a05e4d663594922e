#pragma once

// The thesis study protocol (shared/seeds/001, sections 3.2-3.4 and 4.1) over
// recorded datasets: every (track, configuration, estimator, seed) cell is one
// replay of the same recording, scored with the metrics module, ranked like
// the thesis's Appendices, and reported beside the thesis's own figures.
//
//   phase 1:  16 configurations x 4 tracks x 3 loops       (Appendices 2-13, Tables 2-3)
//   phase 2:  the best 4 x 4 tracks x 5 seeds, 3 loops    (Appendices 16-21)
//   final:    the best configuration x 5 loops, 4 tracks  (Table 4) and the random track (Table 6)
//   faults:   S2 x 4 tracks x 3 loops with 0, 4, 8 and 16 faulty whiskers, a lost array and
//             8 broken or stuck masts (ours)
//
// Outputs under <output_dir>/<phase>/: study.json (one record per run, for
// other tools; identical bytes whatever the number of jobs), report.md,
// snapshots/<track>.png and charts/<track>.png (pictures of the featured
// configuration: S2 where it runs, else the best ranked), and
// runs/<track>/<config>_<estimator>_seed<seed>/ with each replay's outputs.
//
// Simulation is not done here (replay/ never sees the simulator): the caller
// records the datasets that PlanStudy lists and passes their paths.

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "replay/replay_run.h"

namespace wb {

enum class StudyPhase { kPhase1, kPhase2, kFinal, kFaults };

// "1", "2", "final" or "faults"; throws std::invalid_argument otherwise.
StudyPhase ParseStudyPhase(const std::string& text);
// "phase1", "phase2", "final", "faults": the phase's folder and its name in study.json.
std::string StudyPhaseName(StudyPhase phase);

struct StudyOptions {
  StudyPhase phase = StudyPhase::kPhase1;
  uint64_t seed = 1;  // dataset seed of the first (phase 2: S, S+1, ...)
  // Empty: the phase's defaults (see PlanStudy).
  std::vector<std::string> tracks;
  std::vector<std::string> configurations;
  std::vector<std::string> estimators = {"odometry", "thesis", "core"};
  int loops = 0;  // 0: 3 in phases 1 and 2, 5 in the final test (thesis 3.4, 4.2)
  int seeds = 0;  // 0: 5 in phase 2 (thesis 3.4), 1 otherwise
  int jobs = 1;   // replays in parallel; results do not depend on it
  std::string output_dir = "study";
  // A snapshot and a chart of the error per loop per track, in the report.
  bool render = true;
  // Reuse complete results of this build in the run folders (see RunStudy).
  bool reuse_results = true;
  ReplayOptions replay;  // voxel size, zeroing, estimator parameters (configuration/estimator are set per run)
  // Record the datasets with Bullet's per-axis hinge springs instead of the
  // axisymmetric ones (MastOptions::axisymmetric_hinge), as a what-if.
  bool per_axis_hinge = false;
};

struct DatasetKey {
  std::string track;
  int loops = 0;
  uint64_t seed = 0;
  // Broken and stuck masts to simulate (SensorFaultPlanSpec); "" = a healthy robot.
  std::string mast_faults;
  // A calibration spin at this place (simulator/calibration_places.h; track
  // "spin", 1 loop); "" = the track as named.
  std::string place;
  // The masts' hinges bend with Bullet's per-axis springs instead of the
  // axisymmetric spring (MastOptions::axisymmetric_hinge); never for a
  // calibration spin.
  bool per_axis_hinge = false;
  bool operator<(const DatasetKey& other) const;
};
// "<track>_<loops>loops_seed<seed>.mcap"; a calibration spin "spin_<place>_seed<seed>.mcap"; with faulty masts
// "<track>_<loops>loops_seed<seed>_<n>masts_<10 hex of the spec's SHA-256>.mcap"; with per-axis hinges
// "..._per_axis.mcap"
std::string DatasetFileName(const DatasetKey& key);

// One case of the fault study: unit faults injected at replay and/or
// mechanical faults simulated into the recording.
struct FaultCase {
  std::string name;             // "none", "4 whiskers", ..., in study.json's "faults"
  SensorFaultPlan replay_faults;
  std::string mast_faults;      // DatasetKey::mast_faults of the recording it replays
};

// The grid with every default resolved.
struct StudyPlan {
  StudyPhase phase = StudyPhase::kPhase1;
  std::vector<std::string> tracks;
  std::vector<std::string> configurations;
  std::string configurations_source;  // why these configurations (for the report)
  std::vector<std::string> estimators;
  std::vector<uint64_t> seeds;
  int loops = 0;
  // The estimator that ranks configurations: core if it runs, else thesis, else the last one.
  std::string ranking_estimator;
  std::vector<DatasetKey> datasets;  // one per (track, seed, mast faults), in run order
  // Fault cases ("none" only, outside the fault study).
  std::vector<FaultCase> fault_cases;
};

// Fault study: S2, the four tracks, 3 loops, cases "none", "4 whiskers",
// "8 whiskers", "16 whiskers" (MakeRandomSensorFaultPlan over the enabled
// whiskers, seeded by the dataset seed), "array 3 lost" (at 10 s) and
// "8 masts" (4 broken, 4 stuck among the enabled whiskers, simulated: one more
// recording per track).
// Defaults: tracks line, u_shape, circle, eight (final: also random);
// configurations: phase 1 all 16; phase 2 the top 4 by average place in
// <output_dir>/phase1/study.json when it exists, else the thesis's (S1, S2,
// N3, S6); final the best of <output_dir>/phase2/study.json, else the
// thesis's S2. Throws std::invalid_argument for an unknown track,
// configuration or estimator, or loops/seeds/jobs out of range.
StudyPlan PlanStudy(const StudyOptions& options);

// Thesis ranking (Appendices 10-13, 16-21): per track, configurations ordered
// by difference to odometry (best = place 1; ties keep the plan's order), then
// by average place over the tracks, ties broken by average difference.
// `field` is a run record's "difference_pct" or "centralized_difference_pct";
// several seeds of a cell are averaged.
struct RankedConfiguration {
  std::string configuration;
  std::map<std::string, double> difference_pct;  // per track, mean over seeds
  std::map<std::string, int> place;              // per track
  double average_difference_pct = 0.0;
  double average_place = 0.0;
};
std::vector<RankedConfiguration> RankConfigurations(const StudyPlan& plan, const nlohmann::json& runs,
                                                    const std::string& estimator, const std::string& field);

// Means over the study.json runs of one track and estimator (and fault case,
// when given): final-loop RMSE of odometry and estimate, difference, how many
// runs beat odometry, and their loop closures.
struct RunSummary {
  int runs = 0;
  int better_than_odometry = 0;
  double mean_odom_rmse_m = 0.0;
  double mean_est_rmse_m = 0.0;
  double mean_difference_pct = 0.0;
  int accepted = 0, rejected = 0, false_accepted = 0;
};
RunSummary SummariseRuns(const nlohmann::json& runs, const std::string& track, const std::string& estimator,
                         const std::optional<std::string>& faults = std::nullopt);

// Replays every cell of the plan (the datasets must be recorded, one path per
// key), writes study.json and report.md, and returns study.json's content.
// A cell whose run folder holds a complete result of the same recording,
// options and program build is reused, so a killed study continues where it
// stopped. on_progress(done, total, reused) is called after each cell, from
// one thread at a time.
nlohmann::json RunStudy(const StudyOptions& options, const StudyPlan& plan,
                        const std::map<DatasetKey, std::string>& dataset_paths,
                        const std::function<void(int, int, int)>& on_progress = {});

}  // namespace wb
