// The map a replay writes must load in PCL's own reader [pcd-format].
// The only test that includes PCL's io headers, in a program of its own.

#include <gtest/gtest.h>
#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include <cmath>

#include "common/file_util.h"
#include "io/pcd.h"
#include "tests/common/per_test_directory.h"

namespace wb {
namespace {

class PcdInPcl : public PerTestDirectoryTest {};

TEST_F(PcdInPcl, PclLoadsTheReplayMapWithEveryPointInPlace) {
  std::vector<Eigen::Vector3d> points_m;
  for (int i = 0; i < 500; ++i) {
    points_m.emplace_back(0.01 * i - 2.0, std::sin(0.1 * i), 0.001 * (i % 37));
  }
  const std::string path = (dir_ / "map.pcd").string();
  WriteFileAtomically(path, EncodePcd(points_m));

  pcl::PointCloud<pcl::PointXYZ> cloud;
  ASSERT_EQ(pcl::io::loadPCDFile(path, cloud), 0);
  ASSERT_EQ(cloud.size(), points_m.size());
  EXPECT_EQ(cloud.height, 1u);
  for (size_t i = 0; i < points_m.size(); ++i) {
    EXPECT_FLOAT_EQ(cloud[i].x, static_cast<float>(points_m[i].x())) << i;
    EXPECT_FLOAT_EQ(cloud[i].y, static_cast<float>(points_m[i].y())) << i;
    EXPECT_FLOAT_EQ(cloud[i].z, static_cast<float>(points_m[i].z())) << i;
  }
}

TEST_F(PcdInPcl, PclLoadsAnEmptyMap) {
  const std::string path = (dir_ / "empty.pcd").string();
  WriteFileAtomically(path, EncodePcd({}));
  pcl::PCLPointCloud2 cloud;
  ASSERT_EQ(pcl::io::loadPCDFile(path, cloud), 0);
  EXPECT_EQ(cloud.width * cloud.height, 0u);
}

}  // namespace
}  // namespace wb
