#pragma once

// Point-cloud registration behind a plain-data interface: the PCL headers stay
// in registration.cc (they are slow to compile and the CI machine has 2 cores).

#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "slam/internal/se2.h"

namespace wb {
namespace internal {

using Cloud = std::vector<Eigen::Vector3d>;

struct Icp2dOptions {
  // Correspondence distances of successive ICP passes, coarse to fine [m]:
  // the coarse pass pulls a scan in from the odometry drift, the fine one fits it.
  std::vector<double> max_correspondence_m = {0.4, 0.15, 0.06};
  int max_iterations = 30;                // per pass
  double transformation_epsilon = 1e-8;   // PCL: squared translation step [m^2] that counts as converged
  double rotation_epsilon_rad = 1e-4;     // rotation step that counts as converged
  double inlier_distance_m = 0.03;        // a source point this close to the target after alignment fits
  bool IsValid(std::string* why) const;
};

struct Icp2dResult {
  bool converged = false;  // every pass converged (PCL hasConverged)
  Se2 T_target_source;
  double inlier_ratio = 0.0;   // fraction of source points within inlier_distance_m of the target
  double inlier_rmse_m = 0.0;  // RMS nearest-neighbour distance of those points
};

// ICP in SE(2) (x, y, yaw; 3-D nearest neighbours, so box tops and walls at
// different heights do not mix) of source clouds onto one fixed target, whose
// k-d tree is built once for all the alignments tried against it.
class ScanMatcher2d {
 public:
  explicit ScanMatcher2d(const Cloud& target_m);
  ~ScanMatcher2d();
  ScanMatcher2d(const ScanMatcher2d&) = delete;
  ScanMatcher2d& operator=(const ScanMatcher2d&) = delete;

  // Throws std::invalid_argument for options that are not valid.
  Icp2dResult Align(const Cloud& source_m, const Se2& T_target_source_guess, const Icp2dOptions& options);
  // Inlier ratio and RMS distance of 'source_m' placed with 'T_target_source'.
  void Score(const Cloud& source_m, const Se2& T_target_source, double inlier_distance_m, double* inlier_ratio,
             double* inlier_rmse_m) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

struct GicpOptions {
  double max_correspondence_m = 5.0;
  int correspondence_randomness = 20;  // k neighbours per covariance
  int max_iterations = 200;
  double transformation_epsilon = 1e-8;
  bool IsValid(std::string* why) const;
};

struct GicpResult {
  bool converged = false;
  Eigen::Isometry3d T_target_source = Eigen::Isometry3d::Identity();
  double fitness_m2 = 0.0;  // PCL getFitnessScore(): mean squared NN distance, no range limit
};

// PCL's GeneralizedIterativeClosestPoint (6-DoF), as lidarslam_ros2 calls it:
// the target (and its covariances) is kept until the next SetTarget. Needs at
// least 'correspondence_randomness' points in each cloud; Align returns the
// guess, not converged, otherwise.
class GicpMatcher {
 public:
  // Throws std::invalid_argument for options that are not valid.
  explicit GicpMatcher(const GicpOptions& options);
  ~GicpMatcher();
  GicpMatcher(const GicpMatcher&) = delete;
  GicpMatcher& operator=(const GicpMatcher&) = delete;

  void SetTarget(const Cloud& target_m);
  GicpResult Align(const Cloud& source_m, const Eigen::Isometry3d& T_target_source_guess);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// pcl::VoxelGrid: one centroid per occupied voxel of 'leaf_m'.
Cloud VoxelDownsample(const Cloud& points_m, double leaf_m);

}  // namespace internal
}  // namespace wb
