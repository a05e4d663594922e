#pragma once

// "thesis": the lidarslam_ros2 pipeline as the thesis adapted it
// [lidarslam-ros2], the baseline "core" must beat. Front end: scan-to-map GICP of
// every frame's whisker tips, its pose replacing odometry (odometry only as the
// guess), a submap every trans_for_mapupdate of translation. Back end: at each
// submap, the original's candidate rule (FindThesisLoopTarget: its target window
// may hold the newest submap, as there), GICP of the newest submap from the
// identity, accepted on the fitness score alone; pose graph with identity
// information over the front-end poses, the front end never corrected.
// What still differs from the original, and why: docs/thesis_baseline.md.

#include <memory>
#include <string>

#include "common/fields.h"
#include "slam/estimator.h"

namespace wb {

// Every parameter of "thesis"; the comment says where each default comes from
// ([lidarslam-ros2: component code and param/*.yaml]; "thesis" = [thesis: sec. 3.4]).
struct ThesisOptions {
  // scan_matcher
  double trans_for_mapupdate_m = 1.5;  // lidarslam.yaml and code default
  // lidarslam.yaml has 0.5, which leaves no scan of <= 64 tips the 20 points GICP
  // needs (the front end would be odometry); the thesis "modified [the package]
  // to work with smaller amount of data", so no input filter.
  double vg_size_for_input_m = 0.0;
  double vg_size_for_map_m = 0.1;        // code default and lidarslam.yaml
  int num_targeted_cloud = 20;           // lidarslam.yaml
  double gicp_corr_dist_threshold_m = 5.0;  // code default and all yamls
  int gicp_k_correspondences = 20;       // gicp_omp default k_correspondences_
  int gicp_max_iterations = 200;         // gicp_omp default max_iterations_
  bool use_odom = true;                  // foxy lidarslam.yaml; guess = last * odom_prev^-1 * odom_now
  // A submap holds the scans since the previous one: one frame's tips alone
  // (lidarslam's submap is the keyframe's scan) would leave the map nearly empty.
  bool accumulate_scans = true;
  // graph_based_slam
  double voxel_leaf_size_m = 0.1;                  // lidarslam.yaml
  double threshold_loop_closure_score_m2 = 0.7;    // lidarslam.yaml
  double distance_loop_closure_m = 0.5;            // thesis: minimum 0.5 m travelled
  double range_of_searching_loop_closure_m = 5.0;  // thesis maximum 5 m, as the Euclidean bound [lidarslam-ros2]
  int search_submap_num = 2;                       // lidarslam.yaml
  int num_adjacent_pose_constraints = 5;           // code and yamls
  double loop_gicp_corr_dist_m = 30.0;             // hard-coded in the back end
  int loop_gicp_max_iterations = 100;              // back-end GICP
  int optimiser_iterations = 10;                   // g2o optimize(10)

  template <class V>
  void Visit(V& v) {
    v(WB_FIELD(trans_for_mapupdate_m, "front-end translation between submaps"));
    v(WB_FIELD(vg_size_for_input_m, "voxel filter of what the front end registers (scan, target); 0: none"));
    v(WB_FIELD(vg_size_for_map_m, "voxel filter of a submap's tips"));
    v(WB_FIELD(num_targeted_cloud, "submaps in the front end's target"));
    v(WB_FIELD(gicp_corr_dist_threshold_m, "front-end GICP correspondence distance"));
    v(WB_FIELD(gicp_k_correspondences, "neighbours per GICP covariance"));
    v(WB_FIELD(gicp_max_iterations, "front-end GICP iterations"));
    v(WB_FIELD(use_odom, "the odometry motion as the front end's guess"));
    v(WB_FIELD(accumulate_scans, "a submap holds every scan since the previous one"));
    v(WB_FIELD(voxel_leaf_size_m, "voxel filter of a loop target"));
    v(WB_FIELD(threshold_loop_closure_score_m2, "highest GICP fitness score of an accepted loop"));
    v(WB_FIELD(distance_loop_closure_m, "least travel back to a loop candidate"));
    v(WB_FIELD(range_of_searching_loop_closure_m, "distance within which a submap is a loop candidate"));
    v(WB_FIELD(search_submap_num, "submaps either side of the candidate in a loop target"));
    v(WB_FIELD(num_adjacent_pose_constraints, "edges from each submap to those before it"));
    v(WB_FIELD(loop_gicp_corr_dist_m, "loop GICP correspondence distance"));
    v(WB_FIELD(loop_gicp_max_iterations, "loop GICP iterations"));
    v(WB_FIELD(optimiser_iterations, "pose graph iterations"));
  }
  bool IsValid(std::string* why) const;
};

// Throws std::invalid_argument for a voxel size that is not positive and for
// options that are not valid ("estimator 'thesis': " + ThesisOptions::IsValid's why).
std::unique_ptr<Estimator> MakeThesisEstimator(const ThesisOptions& options, double voxel_size_m);

}  // namespace wb
