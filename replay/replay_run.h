#pragma once

// One replay: a recorded dataset, one whisker configuration, one estimator.
// The sensor front end (sensor_front_end.h) turns the recorded frames into
// the estimator's input: odometry, IMU and the tips of the enabled
// whiskers; the run is scored against ground truth (run_scoring.h) and
// written as a run folder (run_outputs.h).

#include <functional>
#include <string>

// The harness's parts, which the studies use beside RunReplay.
#include "replay/dataset_parameters.h"
#include "replay/decoded_recording.h"
#include "replay/replay_options.h"
#include "replay/rm3_bag_source.h"
#include "replay/run_result.h"
#include "replay/sensor_front_end.h"

namespace wb {

struct ReplayResult {
  RunResult run;  // what result.json holds (ToJson)
  // Wall time inside Estimator::Process, and frames per second of it (one
  // thread): the estimator's own speed, without reading and inverting the
  // data. Not in result.json, which stays the same bytes for the same run.
  double estimator_seconds = 0.0;
  double estimator_frames_per_s = 0.0;
};

// Throws std::invalid_argument("replay: <why>") for options that are not
// valid (ReplayOptions::IsValid), and std::runtime_error /
// std::invalid_argument with a clear message for a bad dataset,
// configuration, estimator or output folder.
ReplayResult RunReplay(const std::string& dataset_path, const ReplayOptions& options, const std::string& output_dir,
                       const std::function<void(double)>& on_progress = {});

// The same replay of a recording decoded once for several (DecodeRecording):
// the same result.json and outputs as the file's. Throws
// std::invalid_argument when `decoded` lacks an enabled unit or was decoded
// with other front-end options.
ReplayResult RunReplay(const DecodedRecording& decoded, const ReplayOptions& options, const std::string& output_dir,
                       const std::function<void(double)>& on_progress = {});

// A replay of a robot's bag instead of a dataset (rm3_bag_source.h): scored
// against the bag's ground truth if it has one, else only the estimate and
// the map are written. Throws as RunReplay, and for a bad bag.
ReplayResult RunBagReplay(const std::string& bag_path, const Rm3BagReplayOptions& bag, const ReplayOptions& options,
                          const std::string& output_dir, const std::function<void(double)>& on_progress = {});

}  // namespace wb
