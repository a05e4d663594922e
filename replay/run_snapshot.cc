#include "replay/run_snapshot.h"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "golden/png_io.h"
#include "common/file_util.h"
#include "io/pcd.h"
#include "io/trajectory.h"

namespace wb {

namespace {

SnapshotScene::Path PathOf(const std::string& label, const std::array<uint8_t, 3>& rgb, const Trajectory& poses) {
  SnapshotScene::Path path;
  path.label = label;
  path.rgb = rgb;
  for (const StampedPose& p : poses) path.points_m.push_back(p.T_world_robot.translation());
  return path;
}

}  // namespace

SnapshotScene LoadRunScene(const std::string& run_dir) {
  SnapshotScene scene;
  const std::string result_path = run_dir + "/result.json";
  std::ifstream probe(result_path);
  if (!probe) {
    throw std::runtime_error("'" + run_dir + "' is not a replay result folder: it has no result.json (expected the "
                             "outputs of 'whiskerbench replay')");
  }
  nlohmann::json result;
  try {
    result = nlohmann::json::parse(ReadFileToString(result_path));
    const nlohmann::json& dataset = result.at("dataset");
    std::ostringstream title;
    title.setf(std::ios::fixed);
    title.precision(3);
    title << dataset.at("track").get<std::string>() << " " << result.at("configuration").get<std::string>() << " "
          << result.at("estimator").get<std::string>() << ": RMSE " << result.at("est_rmse_m").get<double>()
          << " m (odometry " << result.at("odom_rmse_m").get<double>() << " m)";
    scene.title = title.str();
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error("'" + result_path + "' is not a replay result: " + e.what());
  }
  scene.map_points_m = DecodePcd(ReadFileToString(run_dir + "/map.pcd"), run_dir + "/map.pcd");
  scene.paths.push_back(PathOf("ground truth", kGroundTruthRgb, ReadTum(run_dir + "/groundtruth.tum")));
  scene.paths.push_back(PathOf("odometry", kOdometryRgb, ReadTum(run_dir + "/odom.tum")));
  scene.paths.push_back(
      PathOf("estimate (" + result["estimator"].get<std::string>() + ")", kEstimateRgb, ReadTum(run_dir + "/estimate.tum")));
  return scene;
}

void RenderRunSnapshot(const std::string& run_dir, const SnapshotOptions& options, const std::string& png_path) {
  WritePng(png_path, RenderSnapshot(LoadRunScene(run_dir), options));
}

}  // namespace wb
