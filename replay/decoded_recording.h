#pragma once

// A recording through the sensor front end once, for every whisker a study
// replays it with: each configuration of a study is then a mask over the same
// decoded frames instead of reading, calibrating and inverting the recording
// again (the front end is most of a replay's time, and no unit's output
// depends on which other units are enabled: each has its own inverse, zeroing
// and health monitor). A replay of a DecodedRecording gives the same bytes as
// RunReplay of the file (tests/replay/decoded_recording_test.cc).

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "common/record_spool.h"
#include "io/dataset_reader.h"
#include "replay/replay_options.h"
#include "replay/run_result.h"
#include "robot_model/whisker_configurations.h"
#include "slam/estimator.h"

namespace wb {

// What the front end made of one recorded frame, for every decoded unit.
struct DecodedFrame {
  Eigen::Isometry3d T_world_robot = Eigen::Isometry3d::Identity();  // ground truth
  EstimatorFrame all_units;  // the estimator's input with every decoded unit
  // Per contact of all_units: the inverse-model tip against the true one, NaN where the
  // whisker was not truly in contact.
  std::vector<double> contact_tip_error_m;
};

struct DecodedRecording {
  std::string dataset_path;
  std::string dataset_sha256;
  DatasetHeader header;
  WhiskerMask units;  // the units decoded; a replay may enable any of them
  ReplayOptions front_end_options;  // zeroing, inverse, faults and detection it was decoded with
  std::vector<DecodedFrame> frames;
  SensorFaultReport fault_report;  // of every decoded unit
};

// Reads and decodes the recording with the front end's options (the
// configuration and estimator of `options` are not used). Throws as RunReplay
// for a bad dataset.
DecodedRecording DecodeRecording(const std::string& dataset_path, const std::string& dataset_sha256,
                                 const WhiskerMask& units, const ReplayOptions& options);

// The estimator's input of one frame with only the units of `mask`, and the
// tip errors of those units appended to `tip_errors_m`.
EstimatorFrame MaskedInput(const DecodedFrame& frame, const WhiskerMask& mask, RecordSpool<double>* tip_errors_m);

// The recording's fault report of the units of `mask` only, as a replay with
// that mask alone reports it.
SensorFaultReport MaskedFaultReport(const SensorFaultReport& report, const WhiskerMask& mask);

// Why a replay with `options` and `mask` may not use `decoded` (other
// front-end options, or an enabled unit that was not decoded); "" if it may.
std::string WhyNotReplayable(const DecodedRecording& decoded, const ReplayOptions& options, const WhiskerMask& mask);

}  // namespace wb
