// The run folder: three TUM paths, the map, summary.md and result.json.

#include "replay/run_outputs.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "io/trajectory.h"
#include "tests/common/per_test_directory.h"
#include "tests/replay/small_run_result.h"

namespace wb {
namespace {

using testing::SmallRun;

std::string ReadAll(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

Eigen::Isometry3d AtX(double x_m) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation().x() = x_m;
  return T;
}

class RunOutputs : public PerTestDirectoryTest {};

TEST_F(RunOutputs, SummaryHasTheLoopTableTheTipsAndTheMap) {
  EXPECT_EQ(SummaryMarkdown(SmallRun()),
            "# Replay: circle, configuration S2, estimator core\n\n"
            "Dataset `d.mcap` (seed 7, sha256 `abc...`), 300 frames, 24 whiskers enabled.\n\n"
            "| loop | odometry RMSE [m] | estimate RMSE [m] | difference [%] | odometry centralized [m] | "
            "estimate centralized [m] |\n|---|---|---|---|---|---|\n"
            "| 1 | 0.200 | 0.050 | 75.0 | 0.100 | 0.040 |\n\n"
            "RMSE of thesis eq. 1 over the path from the start to the end of each loop; difference = (odometry - "
            "estimate) / odometry.\n\n"
            "Whisker tips from the inverse model against the true tips (enabled whiskers in contact): median "
            "0.250 mm, max 2.000 mm over 4 tips. Map: 42 points (`map.pcd`).\n");
}

TEST_F(RunOutputs, WritesEveryFileOfTheRunFolder) {
  FrameSpool frames("run outputs test");
  for (int k = 0; k < 3; ++k) {
    frames.Append({int64_t{k} * 10'000'000, ToPoseRecord(AtX(k)), ToPoseRecord(AtX(2.0 * k)), ToPoseRecord(AtX(3.0 * k))});
  }
  const RunResult result = SmallRun();
  WriteRunOutputs(dir_.string(), frames, {Eigen::Vector3d(1, 2, 3)}, result);

  const Trajectory truth = ReadTum((dir_ / "groundtruth.tum").string());
  const Trajectory odometry = ReadTum((dir_ / "odom.tum").string());
  const Trajectory estimate = ReadTum((dir_ / "estimate.tum").string());
  ASSERT_EQ(estimate.size(), 3u);
  EXPECT_EQ(truth[2].T_world_robot.translation().x(), 2.0);
  EXPECT_EQ(odometry[2].T_world_robot.translation().x(), 4.0);
  EXPECT_EQ(estimate[2].T_world_robot.translation().x(), 6.0);
  EXPECT_EQ(estimate[1].stamp_s, 0.01);
  EXPECT_EQ(ReadAll(dir_ / "estimate.tum").rfind("# estimate of 'core', world frame\n", 0), 0u);
  EXPECT_NE(ReadAll(dir_ / "map.pcd").find("POINTS 1\nDATA binary\n"), std::string::npos);
  EXPECT_EQ(ReadAll(dir_ / "summary.md"), SummaryMarkdown(result));
  EXPECT_EQ(ReadAll(dir_ / "result.json"), ToJson(result).dump(2) + "\n");
}

}  // namespace
}  // namespace wb
