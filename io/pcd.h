#pragma once

// The map format: binary PCD, as PCL reads it.

#include <string>
#include <vector>

#include <Eigen/Core>

namespace wb {

// Binary PCD v0.7, FIELDS x y z (float32), unorganised [pcd-format].
std::string EncodePcd(const std::vector<Eigen::Vector3d>& points_m);
// The inverse, for exactly that layout (what the bench writes). Throws
// std::runtime_error naming `source` and the byte offset of what is wrong.
std::vector<Eigen::Vector3d> DecodePcd(const std::string& bytes, const std::string& source);

}  // namespace wb
