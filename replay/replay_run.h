#pragma once

// One replay: a recorded dataset, one whisker configuration, one estimator.
// Raw Hall readings go through each enabled unit's calibrated inverse model
// (calibrated on the dataset's seeded rig sweep, zeroed on the first frames
// while the robot stands still) to tip points; the estimator sees odometry,
// IMU and those tips; the result is scored against ground truth with the
// metrics module (thesis eq. 1 per loop, centralized, evo APE/RPE), read in
// passes from temporary files that hold every frame's poses (record_spool.h).
//
// Outputs in the run folder: groundtruth.tum, odom.tum, estimate.tum (TUM,
// evo-readable), map.pcd (binary PCD, x y z float32), result.json (every
// metric, provenance), summary.md. Each is written to a temporary name and
// renamed when complete.

#include <functional>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/dataset_reader.h"
#include "replay/metrics.h"
#include "robot_model/tracks.h"
#include "slam/estimator.h"
#include "whisker_model/sensor_faults.h"
#include "whisker_model/whisker_inverse.h"

namespace wb {

struct ReplayOptions {
  std::string configuration = "S2";  // N1..N8, S1..S8 or custom:<list>
  std::string estimator = "odometry";
  nlohmann::json estimator_parameters = nlohmann::json::object();  // overrides of its options by name
  double map_voxel_size_m = 0.01;
  // Rest readings averaged for zeroing (RM3 BiasNoiseSamples: 10, whisker.md 1.1);
  // every dataset starts with the robot standing still for 2 s.
  int zeroing_frames = 10;
  WhiskerInverseOptions inverse;
  // Faults injected into the raw readings before anything reads them (none by default).
  SensorFaultPlan faults;
  // Health monitoring of every enabled unit (SensorHealthMonitor): readings it
  // finds implausible, and every reading of a unit while it is declared
  // faulty, are excluded from the contacts.
  bool detect_faults = true;
};

struct ReplayResult {
  nlohmann::json json;  // the content of result.json
  std::vector<LoopErrors> odometry_per_loop;
  std::vector<LoopErrors> estimate_per_loop;
  ErrorStatistics tip_error;  // inverse-model tips against the true tips, enabled whiskers in contact
  // Per whisker: the faults its monitor declared, and the readings excluded.
  std::map<int, std::vector<SensorHealthMonitor::Declaration>> fault_declarations;
  std::map<int, int64_t> excluded_readings;
  int64_t dropped_frames = 0;
  // Wall time inside Estimator::Process, and frames per second of it (one
  // thread): the estimator's own speed, without reading and inverting the
  // data. Not in result.json, which stays the same bytes for the same run.
  double estimator_seconds = 0.0;
  double estimator_frames_per_s = 0.0;
  size_t map_points = 0;
};

// Throws std::runtime_error / std::invalid_argument with a clear message for a
// bad dataset, configuration, estimator or output folder.
ReplayResult RunReplay(const std::string& dataset_path, const ReplayOptions& options, const std::string& output_dir,
                       const std::function<void(double)>& on_progress = {});

// The sensor model a dataset was recorded with, from its "parameters" metadata
// (robot_model SimulationOptionsToJson); defaults where a key is absent.
void SensorModelFromParameters(const std::string& parameters_json, HallUnitGeometry* geometry,
                               HallSensorOptions* options);

// The track a dataset was recorded on, whose loop starts split the metrics
// into loops: name and loops from the header, the rest from the "parameters"
// metadata (SimulationOptionsToJson); TrackOptions' defaults where a key is
// absent (the simulation writes the track seed, the warm-up turns and the
// start only when they differ from them).
TrackOptions TrackOptionsOfDataset(const DatasetHeader& header);

// A raw reading as place recognition takes it (EstimatorFrame::readings): each
// axis mapped linearly from [-linear range, +linear range] to [0, 1].
NormalisedReading NormaliseReading(int whisker, const std::array<int16_t, 3>& reading_lsb,
                                   const HallSensorOptions& hall);

}  // namespace wb
