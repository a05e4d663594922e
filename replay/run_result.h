#pragma once

// What a replay found, as types: everything result.json holds. ToJson gives
// that file's content; it is the one place the run's JSON is made.

#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "replay/metrics.h"
#include "whisker_model/sensor_faults.h"

namespace wb {

// The dataset replayed, from its file and header.
struct DatasetProvenance {
  std::string path;
  std::string sha256;  // of the file
  uint64_t seed = 0;
  std::string track;
  int loops = 0;
  std::string library;  // the writer's name and version
  double sensor_rate_hz = 0.0;
};

// The replay options result.json records (ReplayOptions).
struct RunParameters {
  double map_voxel_size_m = 0.0;
  int zeroing_frames = 0;
  double contact_threshold_sigmas = 0.0;
};

// Thesis eq. 1 of one loop, odometry and estimate.
struct LoopScore {
  LoopErrors odometry;
  LoopErrors estimate;
  // ImprovementOverOdometryPercent of the two, from the start to the loop's end.
  double difference_pct = 0.0;
};

// evo APE and RPE statistics (translation part, metres).
struct ApeScores {
  ErrorStatistics odometry, estimate;
  ErrorStatistics estimate_se2_aligned;  // after the planar Umeyama alignment
};
struct RpeScores {
  ErrorStatistics odometry, estimate;
};

// One accepted loop closure against the ground truth's relative pose.
struct LoopClosureScore {
  double from_s = 0.0, to_s = 0.0;
  double error_m = 0.0, error_deg = 0.0;
  bool is_false = false;  // beyond LoopClosureScores::false_beyond_*
};

// How far the accepted closures are off the ground truth: median, 95th
// percentile (linear between order statistics, numpy.percentile's default)
// and maximum, in translation and in rotation; NaN without a closure.
struct ClosureErrorDistribution {
  double median_m = std::nan(""), p95_m = std::nan(""), max_m = std::nan("");
  double median_deg = std::nan(""), p95_deg = std::nan(""), max_deg = std::nan("");
};

struct LoopClosureScores {
  int accepted = 0;
  int rejected = 0;
  int false_accepted = 0;
  // Accepted closures off by more than the strict tolerance (not necessarily false).
  int beyond_strict = 0;
  std::vector<LoopClosureScore> each;  // per accepted closure
  ClosureErrorDistribution errors;  // of `each`
  // A closure is false beyond either error.
  double false_beyond_translation_m = 0.0;
  double false_beyond_rotation_deg = 0.0;
  // And counted in beyond_strict beyond either of these.
  double strict_beyond_translation_m = 0.0;
  double strict_beyond_rotation_deg = 0.0;
};

// One whisker its health monitor declared faulty or excluded readings of.
struct WhiskerHealth {
  int whisker = 0;
  std::vector<SensorHealthMonitor::Declaration> declared;
  int64_t excluded_readings = 0;
};

struct SensorFaultReport {
  std::vector<SensorFault> injected;  // ReplayOptions::faults
  double dropped_frame_fraction = 0.0;
  int64_t dropped_frames = 0;
  bool detection = true;                   // ReplayOptions::detect_faults
  std::vector<WhiskerHealth> per_whisker;  // in whisker order
  int64_t excluded_readings = 0;           // over every whisker
};

// A replay of a robot's bag (io/rm3_bag.h) instead of a dataset: what it was
// read with and what it lacked.
struct BagReplayReport {
  std::string whiskers_topic, odometry_topic, imu_topic;
  std::string truth_topic;  // "" without ground truth: the run is not scored
  std::string units;        // "nominal" or the dataset whose units the bag was recorded with
  std::string representation;  // of the first WhiskerArray
  int64_t whisker_messages = 0;
  // WhiskerArrays before the first or after the last odometry, IMU or truth message.
  int64_t scans_outside_coverage = 0;
  // Readings of enabled whiskers that the array left out or flagged has_error.
  int64_t unavailable_readings = 0;
  // Enabled whiskers with no reading to zero on, left out of the run.
  std::vector<int> unzeroed_whiskers;
};

struct RunResult {
  std::string whiskerbench_version;
  DatasetProvenance dataset;
  std::string configuration;
  int enabled_whiskers = 0;
  std::string estimator;
  nlohmann::json estimator_parameters;  // Estimator::Parameters(): every option in effect
  nlohmann::json estimator_overrides;   // ReplayOptions::estimator_parameters
  std::string build_id;
  RunParameters parameters;
  int64_t frames = 0;
  std::vector<LoopScore> per_loop;  // at least one; the last ends with the data
  ApeScores ape;
  RpeScores rpe;
  LoopClosureScores loop_closures;
  // The estimator's merged revisits scored the same way (none rejected).
  LoopClosureScores revisit_merges;
  nlohmann::json estimator_statistics;  // Estimator::Statistics()
  SensorFaultReport sensor_faults;
  ErrorStatistics tip_error;  // inverse-model tips against the true tips, enabled whiskers in contact
  size_t map_points = 0;
  // False for a bag without ground truth: then no metric above is filled in,
  // and result.json leaves them out.
  bool scored = true;
  std::optional<BagReplayReport> bag;  // a bag's replay only
};

// The content of result.json.
nlohmann::json ToJson(const RunResult& result);
// Its parts that other results share (trajectory_score.h): one loop's eq. 1
// errors, and evo's statistics.
nlohmann::json ToJson(const ThesisErrors& errors);
nlohmann::json ToJson(const ErrorStatistics& statistics);

}  // namespace wb
