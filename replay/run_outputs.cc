#include "replay/run_outputs.h"

#include <sstream>

#include "common/file_util.h"
#include "io/pcd.h"
#include "io/trajectory.h"

namespace wb {

std::string SummaryMarkdown(const RunResult& r) {
  std::ostringstream md;
  md.setf(std::ios::fixed);
  md.precision(3);
  md << "# Replay: " << r.dataset.track << ", configuration " << r.configuration << ", estimator "
     << r.estimator << "\n\n";
  md << "Dataset `" << r.dataset.path << "` (seed " << r.dataset.seed << ", sha256 `"
     << r.dataset.sha256.substr(0, 16) << "...`), " << r.frames << " frames, " << r.enabled_whiskers
     << " whiskers enabled.\n\n";
  if (!r.scored) {
    md << "The bag has no ground truth, so the run is not scored. Map: " << r.map_points << " points (`map.pcd`).\n";
    return md.str();
  }
  md << "| loop | odometry RMSE [m] | estimate RMSE [m] | difference [%] | odometry centralized [m] | estimate "
        "centralized [m] |\n|---|---|---|---|---|---|\n";
  for (size_t k = 0; k < r.per_loop.size(); ++k) {
    const ThesisErrors& o = r.per_loop[k].odometry.up_to_loop_end;
    const ThesisErrors& e = r.per_loop[k].estimate.up_to_loop_end;
    md << "| " << k + 1 << " | " << o.rmse_m << " | " << e.rmse_m << " | ";
    md.precision(1);
    md << r.per_loop[k].difference_pct << " | ";
    md.precision(3);
    md << o.centralized_rmse_m << " | " << e.centralized_rmse_m << " |\n";
  }
  md << "\nRMSE of thesis eq. 1 over the path from the start to the end of each loop; difference = (odometry - "
        "estimate) / odometry.\n\n";
  md << "Whisker tips from the inverse model against the true tips (enabled whiskers in contact): median "
     << r.tip_error.median_m * 1e3 << " mm, max " << r.tip_error.max_m * 1e3 << " mm over " << r.tip_error.count
     << " tips. Map: " << r.map_points << " points (`map.pcd`).\n";
  return md.str();
}

void WriteRunOutputs(const std::string& output_dir, const FrameSpool& frames,
                     const std::vector<Eigen::Vector3d>& map, const RunResult& result) {
  if (result.scored) {
    WriteTum(output_dir + "/groundtruth.tum", SpooledPath(frames, PoseSource::kGroundTruth),
             "ground truth, world frame");
  }
  WriteTum(output_dir + "/odom.tum", SpooledPath(frames, PoseSource::kOdometry),
           "odometry, odom frame (= world at the start)");
  WriteTum(output_dir + "/estimate.tum", SpooledPath(frames, PoseSource::kEstimate),
           "estimate of '" + result.estimator + "', world frame");
  WriteFileAtomically(output_dir + "/map.pcd", EncodePcd(map));
  WriteFileAtomically(output_dir + "/summary.md", SummaryMarkdown(result));
  // Last: a result.json means every output of the run is complete (the study's cache relies on it).
  WriteFileAtomically(output_dir + "/result.json", ToJson(result).dump(2) + "\n");
}

}  // namespace wb
