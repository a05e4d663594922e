#pragma once

#include <Eigen/Core>
#include <cmath>
#include <map>
#include <tuple>
#include <vector>

namespace wb {
namespace internal {

// First point per voxel. A std::map keeps the output order independent of
// hashing, so maps are byte-identical per run; memory grows with the mapped
// area, not with how often it is revisited.
class VoxelMap {
 public:
  explicit VoxelMap(double voxel_size_m) : voxel_size_m_(voxel_size_m) {}
  // Returns true if 'p_m' opened a new voxel.
  bool Insert(const Eigen::Vector3d& p_m) {
    const auto key = std::make_tuple(static_cast<long>(std::floor(p_m.x() / voxel_size_m_)),
                                     static_cast<long>(std::floor(p_m.y() / voxel_size_m_)),
                                     static_cast<long>(std::floor(p_m.z() / voxel_size_m_)));
    return voxels_.emplace(key, p_m).second;
  }
  std::vector<Eigen::Vector3d> Points() const {
    std::vector<Eigen::Vector3d> points;
    points.reserve(voxels_.size());
    for (const auto& [key, point] : voxels_) points.push_back(point);
    return points;
  }
  size_t size() const { return voxels_.size(); }

 private:
  double voxel_size_m_;
  std::map<std::tuple<long, long, long>, Eigen::Vector3d> voxels_;
};

}  // namespace internal
}  // namespace wb
