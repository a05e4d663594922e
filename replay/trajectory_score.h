#pragma once

// Two trajectories from anywhere (TUM files of another SLAM, evo's inputs)
// scored with the metrics a replay scores its run with (metrics.h): thesis
// eq. 1 and the centralized RMSE over the whole run and per loop, evo APE and
// RPE. `whiskerbench score` prints this; ToJson is its one JSON form.

#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/trajectory.h"
#include "replay/metrics.h"

namespace wb {

struct TrajectoryScoreOptions {
  // Where each loop ends, as ground-truth stamps: strictly increasing, within
  // the associated ground truth; empty: the whole run only (a TUM file does
  // not know its loops).
  std::vector<double> loop_ends_s;
  // evo's defaults (10 ms, no offset); the bench's own files share one time base.
  AssociationOptions association;
  // Alignment of the estimate for the APE only, evo's default none; eq. 1 and
  // the RPE are never aligned (eq. 1 is defined on the paths as they are).
  ApeOptions ape;
  RpeOptions rpe;  // evo's defaults: consecutive poses

  bool IsValid(std::string* why) const;
};

// What ScoreTrajectories found.
struct TrajectoryScore {
  size_t reference_poses = 0;
  size_t estimate_poses = 0;
  size_t associated_poses = 0;  // the pairs every metric is over (AssociateByStamp)
  TrajectoryScoreOptions options;
  ThesisErrors whole_run;  // eq. 1 and centralized over every pair
  std::vector<LoopErrors> per_loop;  // one per loop end; empty without
  ApeResult ape;  // after options.ape's alignment
  RpeResult rpe;
};

// Associates the estimate with the reference (ground truth) by stamp, then
// scores the pairs. Throws std::invalid_argument for options that are not
// valid, a loop end outside the associated ground truth or a loop without a
// pose, and what the metrics throw (std::runtime_error when no stamps match).
TrajectoryScore ScoreTrajectories(const Trajectory& reference, const Trajectory& estimate,
                                  const TrajectoryScoreOptions& options = {});

// The APE alignment by the name `score --align` takes: none, se2, se3 (evo
// -a) or sim3 (evo -as). Throws std::invalid_argument for another name.
ApeOptions ParseApeAlignment(const std::string& name);
// The name of an alignment ("sim2" for planar alignment with scale).
std::string ApeAlignmentName(const ApeOptions& options);

// The content of `score --json`; errors and statistics as result.json writes them.
nlohmann::json ToJson(const TrajectoryScore& score);

}  // namespace wb
