#pragma once

// Pictures of replay runs: a run folder (groundtruth.tum, odom.tum,
// estimate.tum, map.pcd, result.json) as a golden/ snapshot scene, and the
// error per loop of several runs as a chart.

#include <string>
#include <vector>

#include "golden/chart.h"
#include "golden/snapshot.h"

namespace wb {

// Path colours of every snapshot: ground truth black, odometry purple, the
// estimate blue; the map coloured by height as in the thesis figures.
inline constexpr std::array<uint8_t, 3> kGroundTruthRgb{20, 20, 20};
inline constexpr std::array<uint8_t, 3> kOdometryRgb{142, 68, 173};
inline constexpr std::array<uint8_t, 3> kEstimateRgb{0, 114, 189};

// Throws std::runtime_error naming the file that is missing or malformed.
SnapshotScene LoadRunScene(const std::string& run_dir);

// Renders a run folder and writes the PNG (temporary name, then rename).
void RenderRunSnapshot(const std::string& run_dir, const SnapshotOptions& options, const std::string& png_path);

}  // namespace wb
