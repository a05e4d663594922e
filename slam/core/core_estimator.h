#pragma once

// "core": our whisker SLAM. Contacts are gathered into keyframes with
// odometry; the keyframes of one contact episode (a box or wall passing the
// whiskers) form a local scan, which is registered (PCL ICP in SE(2)) against
// the map of an earlier pass and verified before it becomes a loop edge of an
// SE(2) pose graph (Ceres) whose odometry edges carry the odometry noise model.

#include <memory>
#include <nlohmann/json.hpp>

#include "slam/estimator.h"
#include "slam/internal/heading_drift.h"
#include "slam/internal/odometry_scale.h"

namespace wb {

// Every parameter of "core"; the comment says where each default comes from.
struct CoreOptions {
  // Keyframes (pose-graph nodes). Short, so the correction interpolated between
  // two nodes stays small; odometry is accurate over a few decimetres.
  double keyframe_distance_m = 0.25;  // travelled odometry distance per node
  double keyframe_rotation_rad = 0.2;  // turning on the spot also makes nodes
  double node_voxel_m = 0.01;  // first tip per voxel within a node: a dragging tip moves 2 mm per frame

  // Local scans: one per contact episode. A 0.2 m box meets the 0.525 m long
  // whisker field over about 0.75 m of travel (docs/tracks.md, docs/whiskers.md).
  double scan_end_gap_m = 0.3;     // contact-free travel that ends an episode
  double scan_max_length_m = 1.5;  // longer episodes (walls) are cut
  int scan_min_points = 40;        // fewer tips constrain little (slam.md 5.1: GICP wants >= 20 per neighbourhood)

  // Loop candidates (slam.md 4: distance_loop_closure, range_of_searching_loop_closure).
  double loop_min_travel_gap_m = 4.0;  // > scan + target window, so a scan never meets its own pass
  double loop_search_radius_m = 1.0;   // around the current estimate; drift between passes stays below it
  // Target: the candidate pass within this travel either side; it must cover
  // a whole scan (scan_max_length_m) plus the correction (max_correction_m),
  // or a scan that runs past the target's end fits better one box off.
  double loop_target_window_m = 2.0;
  int loop_max_candidates = 3;         // passes tested per scan (hdl_graph_slam tests several)
  // Which: the most recent passes, and with this the last of them replaced by
  // an older pass, each in turn (one more each scan). Recent passes alone copy
  // a drifted stretch forward: on the 1 km random track (seed 1, S2) a 9 deg
  // heading jump in a stretch without contact stayed in every later pass,
  // closed only to its drifted predecessors (docs/performance.md).
  bool loop_older_passes_in_turn = true;
  // Only passes driven the same way (forward or reverse) as the scan: on the
  // U-shape a reverse scan fitted a forward pass 5 deg off (seed 1, S3).
  bool same_direction_only = true;
  int loop_target_min_points = 40;

  // Registration and verification.
  double icp_coarse_correspondence_m = 0.4;  // pulls in up to about the search radius
  double icp_fine_correspondence_m = 0.06;
  int icp_max_iterations = 30;               // per pass (coarse, 0.15 m, fine)
  double inlier_distance_m = 0.02;           // tips are within 1-12 mm of the truth (docs/replay.md)
  // Same-direction passes fit with 0.9-1.0 of the tips within 2 cm; a pass in
  // the other direction (masts trail the other way) or a wrong place fits
  // worse (measured on the circle and line tracks, seed 1).
  double min_inlier_ratio = 0.85;
  double max_inlier_rmse_m = 0.01;
  double max_correction_m = 0.6;     // largest plausible drift correction between passes
  // Heading drift between passes: the gyro's scale error alone (odom_sigma_yaw_per_rad, 1.5 %) is
  // 0.094 rad (1 sigma) over one loop's 2 pi of turning, which a first closure after a full loop
  // must absorb (the circle with N3 needed 0.103 rad); 0.25 rad is 2.7 sigma of that.
  double max_correction_rad = 0.25;
  // Repeated patterns: ICP restarted from this many guesses on each of two
  // rings (radius max_correction_m / 2 and max_correction_m) around the prior,
  // and from the prior turned by +-max_correction_rad, must not end in another
  // fit about as good; 0 switches the test off.
  int ambiguity_restarts = 8;
  double ambiguity_tolerance_m = 0.05;      // a restart ending this close agrees
  double ambiguity_tolerance_rad = 0.03;    // the replay calls a loop false beyond 5 deg (0.087 rad)
  double ambiguity_inlier_fraction = 0.85;  // of the solution's inlier ratio: a rival fit

  // Pose graph. Odometry sigmas from docs/odometry.md: forward slip ~6 %,
  // lateral below 1 %, gyro scale error 1.5 %, gyro bias left after averaging
  // 2 s of 3.39e-4 rad/s/sqrt(Hz) white noise at the start (2.4e-4 rad/s).
  double odom_sigma_along_per_m = 0.06;
  double odom_sigma_lateral_per_m = 0.01;
  double odom_sigma_yaw_per_rad = 0.015;
  double odom_sigma_yaw_per_s = 2.4e-4;
  // The bias then walks (docs/odometry.md: 3.88e-5 rad/s^2/sqrt(Hz), ADIS16448):
  // its sigma at run time t is sqrt(odom_sigma_yaw_per_s^2 + walk^2 t), 2e-3 rad/s after an hour.
  double odom_bias_walk_radps_per_sqrt_s = 3.88e-5;
  double odom_sigma_floor_m = 0.001;
  double odom_sigma_floor_rad = 0.0005;
  double loop_sigma_m = 0.02;    // about the inlier distance
  double loop_sigma_rad = 0.01;
  double loop_huber_scale = 2.0;  // whitened: residuals beyond 2 sigma count linearly
  int optimiser_iterations = 30;

  // Revisits (a reduced pose graph, Johannsson et al., ICRA 2013): a node
  // merge_lag_m of travel old that lies on ground an earlier pass mapped is
  // merged into that pass's nearest node driven the same way (within
  // merge_radius_m and merge_max_yaw_rad): it keeps its pose relative to that
  // node, its edges move onto it and fuse with those of earlier revisits, and
  // its tips stay in the map. So the graph grows with the ground covered, not
  // with the run. false keeps every node (a full pose graph).
  bool merge_revisits = true;
  // After the loop closures of the scan the node is in: a scan ends within
  // scan_max_length_m + scan_end_gap_m (1.8 m) of its first node, and the next
  // box's scan is tried within about as much again.
  double merge_lag_m = 4.0;
  double merge_radius_m = 0.25;     // keyframe_distance_m: a pass's nodes are this far apart
  double merge_max_yaw_rad = 0.3;   // beyond, the whiskers face other ground (keyframe_rotation_rad 0.2 per node)
  int merge_kept_passes = 1;  // passes of a place kept in the graph before later ones merge

  // Place recognition (place_recognition.h) as one more test of a loop
  // candidate: the scan must look like the target pass in the raw whisker
  // fields too. Passes when the best difference score between their touching
  // templates is at most place_threshold; take a spin calibration's s_thresh.
  // <= 0 switches the test off, the default: the geometry alone decides, as
  // before, and EstimatorFrame::readings are not used.
  double place_threshold = 0.0;
  int place_window_frames = 5;  // frames per template (SuperTemplateOptions); the calibration's window

  // The gyro's heading drift (rate and per radian turned) measured by the
  // loop closures over the recent window and applied to the odometry of new
  // nodes (heading_drift.h). The window is recent enough for the walking bias:
  // it moves by 6.7e-4 rad/s (1 sigma) in 300 s.
  bool heading_drift_estimation = true;
  double heading_drift_window_s = 300.0;
  internal::HeadingDriftOptions heading_drift;

  // Odometry distance scale from the whiskers passing edges (odometry_scale.h);
  // the live graph adopts a new estimate when it moved by scale_refresh_change.
  bool scale_estimation = true;
  double scale_refresh_change = 0.002;
  internal::OdometryScaleOptions scale;
};

std::unique_ptr<Estimator> MakeCoreEstimator(double voxel_size_m, const nlohmann::json& overrides);

}  // namespace wb
