#pragma once

// The run folder of one replay: groundtruth.tum (scored runs only), odom.tum, estimate.tum (TUM,
// evo-readable), map.pcd (binary PCD, x y z float32), summary.md and
// result.json (every metric, provenance). Each is written to a temporary
// name and renamed when complete.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "replay/frame_poses.h"
#include "replay/run_result.h"

namespace wb {

// Writes every output; result.json last, so that its presence means the run
// folder is complete (the study's cache relies on it).
void WriteRunOutputs(const std::string& output_dir, const FrameSpool& frames,
                     const std::vector<Eigen::Vector3d>& map, const RunResult& result);

// The content of summary.md: the per-loop table, the tips and the map.
std::string SummaryMarkdown(const RunResult& result);

}  // namespace wb
