#pragma once

// Where a replay's frames come from: a dataset through the sensor front end,
// a dataset decoded once for a study (decoded_recording.h), or a robot's bag
// (rm3_bag_source.h). RunReplay drives the estimator over any of them alike.

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "common/record_spool.h"
#include "replay/run_result.h"
#include "slam/estimator.h"
#include "whisker_model/whisker_layout.h"

namespace wb {

class FrameSource {
 public:
  // Gets the ground-truth pose (identity without ground truth) and the estimator's input of each frame in order.
  using Visitor = std::function<void(const Eigen::Isometry3d& T_world_robot, const EstimatorFrame& input)>;
  virtual ~FrameSource() = default;

  virtual const std::string& dataset_path() const = 0;
  // The data as result.json describes it (the file's SHA-256 is computed on the first call).
  virtual DatasetProvenance Provenance() const = 0;
  virtual const std::array<WhiskerMount, kNumWhiskers>& mounts() const = 0;
  virtual double frame_rate_hz() const = 0;
  // Expected length of the data from its first frame, for the progress fraction.
  virtual double duration_s() const = 0;
  // False if the frames come without ground truth: the run is then not scored.
  virtual bool has_ground_truth() const { return true; }
  // Where the loops of the per-loop metrics end, the last at `last_stamp_s`.
  virtual std::vector<double> LoopEnds(double last_stamp_s) const = 0;

  // Returns the number of frames passed to `visit`.
  virtual uint64_t ForEachFrame(const Visitor& visit) = 0;
  // After ForEachFrame:
  virtual const RecordSpool<double>& tip_errors_m() const = 0;
  virtual SensorFaultReport FaultReport() const = 0;
  // What else result.json says of this source (a bag's report); nothing by default.
  virtual void Describe(RunResult*) const {}
};

}  // namespace wb
