#include "slam/thesis/thesis_estimator.h"

#include <algorithm>
#include <stdexcept>

#include "slam/internal/keyframe_correction.h"
#include "common/option_rules.h"
#include "slam/internal/pose_graph.h"
#include "slam/internal/registration.h"
#include "slam/internal/se2.h"
#include "slam/internal/voxel_map.h"
#include "slam/thesis/thesis_loop_target.h"

namespace wb {

bool ThesisOptions::IsValid(std::string* why) const {
  return FieldsAreFinite(*this, why) && RequirePositive(trans_for_mapupdate_m, "trans_for_mapupdate_m", why) &&
         RequireNotNegative(vg_size_for_input_m, "vg_size_for_input_m", why) &&
         RequireNotNegative(vg_size_for_map_m, "vg_size_for_map_m", why) &&
         RequireAtLeast(num_targeted_cloud, 1, "num_targeted_cloud", why) &&
         RequirePositive(gicp_corr_dist_threshold_m, "gicp_corr_dist_threshold_m", why) &&
         RequireAtLeast(gicp_k_correspondences, 1, "gicp_k_correspondences", why) &&
         RequireAtLeast(gicp_max_iterations, 1, "gicp_max_iterations", why) &&
         RequireNotNegative(voxel_leaf_size_m, "voxel_leaf_size_m", why) &&
         RequireNotNegative(threshold_loop_closure_score_m2, "threshold_loop_closure_score_m2", why) &&
         RequireNotNegative(distance_loop_closure_m, "distance_loop_closure_m", why) &&
         RequirePositive(range_of_searching_loop_closure_m, "range_of_searching_loop_closure_m", why) &&
         RequireAtLeast(search_submap_num, 0, "search_submap_num", why) &&
         RequireAtLeast(num_adjacent_pose_constraints, 1, "num_adjacent_pose_constraints", why) &&
         RequirePositive(loop_gicp_corr_dist_m, "loop_gicp_corr_dist_m", why) &&
         RequireAtLeast(loop_gicp_max_iterations, 1, "loop_gicp_max_iterations", why) &&
         RequireAtLeast(optimiser_iterations, 0, "optimiser_iterations", why);
}

namespace {

using internal::Cloud;

struct Submap {
  Eigen::Isometry3d T_world_submap = Eigen::Isometry3d::Identity();  // front-end pose, never revised
  double distance_m = 0.0;  // summed keyframe displacements (SubMap.distance)
  int64_t stamp_ns = 0;
  int first_frame = 0;
  Cloud tips_submap_m;
};

struct LoopEdge {
  int from = 0;
  int to = 0;
  Eigen::Isometry3d T_from_to = Eigen::Isometry3d::Identity();
};

Cloud Transformed(const Cloud& points, const Eigen::Isometry3d& T) {
  Cloud out;
  out.reserve(points.size());
  for (const Eigen::Vector3d& p : points) out.push_back(T * p);
  return out;
}

class ThesisEstimator : public Estimator {
 public:
  ThesisEstimator(double voxel_size_m, const ThesisOptions& options)
      : options_(options),
        voxel_size_m_(voxel_size_m),
        front_gicp_(internal::GicpOptions{options.gicp_corr_dist_threshold_m, options.gicp_k_correspondences,
                                          options.gicp_max_iterations, 1e-8}) {}

  std::string name() const override { return "thesis"; }

  Eigen::Isometry3d Process(const EstimatorFrame& frame) override {
    Cloud scan_robot_m;
    for (const TipObservation& tip : frame.contacts) scan_robot_m.push_back(tip.tip_robot_m);
    const int frame_index = static_cast<int>(T_front_frame_.size());

    if (submaps_.empty()) {
      T_world_robot_ = frame.T_odom_robot;  // initial pose: the world is the odometry frame at the start
    } else {
      const Eigen::Isometry3d guess =
          options_.use_odom ? T_world_robot_ * T_odom_previous_.inverse() * frame.T_odom_robot : T_world_robot_;
      // Convergence and fitness unchecked, as in lidarslam's receiveCloud; the
      // input filter is the registration's alone, the map keeps the raw scan.
      T_world_robot_ =
          front_gicp_.Align(internal::VoxelDownsample(scan_robot_m, options_.vg_size_for_input_m), guess)
              .T_target_source;
    }
    T_odom_previous_ = frame.T_odom_robot;
    T_front_frame_.Append(ToPoseRecord(T_world_robot_));
    for (const Eigen::Vector3d& p : scan_robot_m) pending_world_m_.push_back(T_world_robot_ * p);

    const bool keyframe =
        submaps_.empty() ||
        (T_world_robot_.translation() - submaps_.back().T_world_submap.translation()).norm() >=
            options_.trans_for_mapupdate_m;
    if (keyframe) AddSubmap(frame.stamp_ns, frame_index, scan_robot_m);
    return T_world_robot_;
  }

  std::vector<Eigen::Vector3d> Map() const override {
    const std::vector<Se2> poses = FinalPoses();
    internal::VoxelMap map(voxel_size_m_);
    for (size_t k = 0; k < submaps_.size(); ++k) {
      const Eigen::Isometry3d T_world_submap = LiftToIsometry3d(Correction(poses, k)) * submaps_[k].T_world_submap;
      for (const Eigen::Vector3d& p : submaps_[k].tips_submap_m) map.Insert(T_world_submap * p);
    }
    return map.Points();
  }

  bool VisitOptimisedTrajectory(const std::function<void(const Eigen::Isometry3d&)>& visit) const override {
    const std::vector<Se2> poses = FinalPoses();
    std::vector<int> first_frame;
    std::vector<Se2> correction;
    for (size_t k = 0; k < submaps_.size(); ++k) {
      first_frame.push_back(submaps_[k].first_frame);
      correction.push_back(Correction(poses, k));
    }
    internal::CorrectFrames(T_front_frame_, first_frame, correction, visit);
    return true;
  }

  std::vector<LoopClosure> AcceptedLoopClosures() const override {
    std::vector<LoopClosure> closures;
    for (const LoopEdge& e : loop_edges_) {
      closures.push_back({submaps_[static_cast<size_t>(e.from)].stamp_ns, submaps_[static_cast<size_t>(e.to)].stamp_ns,
                          e.T_from_to});
    }
    return closures;
  }
  int RejectedLoopClosures() const override { return rejected_; }
  nlohmann::json Parameters() const override { return FieldsToJson(options_); }

 private:
  Se2 Correction(const std::vector<Se2>& poses, size_t k) const {
    return poses[k] * ProjectToSe2(submaps_[k].T_world_submap).inverse();
  }

  void AddSubmap(int64_t stamp_ns, int frame_index, const Cloud& scan_robot_m) {
    Submap submap;
    submap.T_world_submap = T_world_robot_;
    submap.stamp_ns = stamp_ns;
    submap.first_frame = frame_index;
    if (!submaps_.empty()) {
      submap.distance_m = submaps_.back().distance_m +
                          (T_world_robot_.translation() - submaps_.back().T_world_submap.translation()).norm();
    }
    const Cloud raw = options_.accumulate_scans ? Transformed(pending_world_m_, T_world_robot_.inverse()) : scan_robot_m;
    submap.tips_submap_m = internal::VoxelDownsample(raw, options_.vg_size_for_map_m);
    pending_world_m_.clear();
    submaps_.push_back(std::move(submap));

    // Front-end target: this submap and the previous num_targeted_cloud - 1,
    // through the input filter but for the first (updateMap and initializeMap).
    const int last = static_cast<int>(submaps_.size()) - 1;
    const Cloud target_world_m = SubmapsInWorld(std::max(0, last - options_.num_targeted_cloud + 1), last);
    front_gicp_.SetTarget(last == 0 ? target_world_m
                                    : internal::VoxelDownsample(target_world_m, options_.vg_size_for_input_m));
    SearchLoop();
  }

  // The tips of submaps first..last at their front-end poses.
  Cloud SubmapsInWorld(int first, int last) const {
    Cloud world_m;
    for (int k = first; k <= last; ++k) {
      const Submap& s = submaps_[static_cast<size_t>(k)];
      for (const Eigen::Vector3d& p : s.tips_submap_m) world_m.push_back(s.T_world_submap * p);
    }
    return world_m;
  }

  // graph_based_slam searchLoop for the latest submap: its cloud, in the world
  // at its front-end pose, registered from the identity onto the candidate's
  // window ([lidarslam-ros2: graph_based_slam_component.cpp]).
  void SearchLoop() {
    const int latest = static_cast<int>(submaps_.size()) - 1;
    const Submap& l = submaps_.back();
    std::vector<ThesisSubmapPlace> places;
    for (const Submap& s : submaps_) places.push_back({s.T_world_submap.translation(), s.distance_m});
    const ThesisLoopTarget window =
        FindThesisLoopTarget(places, options_.distance_loop_closure_m, options_.range_of_searching_loop_closure_m,
                             options_.search_submap_num);
    if (window.candidate < 0) return;
    const int id_min = window.candidate;
    const Cloud target_world_m = internal::VoxelDownsample(SubmapsInWorld(window.first_target, window.last_target),
                                                           options_.voxel_leaf_size_m);
    const Cloud source_world_m = Transformed(l.tips_submap_m, l.T_world_submap);
    const size_t needed = static_cast<size_t>(options_.gicp_k_correspondences);
    if (source_world_m.size() < needed || target_world_m.size() < needed) return;
    internal::GicpMatcher back_gicp(internal::GicpOptions{options_.loop_gicp_corr_dist_m, options_.gicp_k_correspondences,
                                                          options_.loop_gicp_max_iterations, 1e-8});
    back_gicp.SetTarget(target_world_m);
    const internal::GicpResult fit = back_gicp.Align(source_world_m, Eigen::Isometry3d::Identity());
    if (!(fit.fitness_m2 < options_.threshold_loop_closure_score_m2)) {
      ++rejected_;
      return;
    }
    const Eigen::Isometry3d T_candidate = submaps_[static_cast<size_t>(id_min)].T_world_submap;
    loop_edges_.push_back({id_min, latest, T_candidate.inverse() * (fit.T_target_source * l.T_world_submap)});
  }

  // doPoseAdjustment over every submap, rebuilt from the front-end poses:
  // adjacent edges from the previous num_adjacent_pose_constraints submaps and
  // all loop edges, g2o's identity information (its rotation error vec(q)
  // weighs (yaw/2)^2, so 1/4 on yaw here, [g2o: edge_se3.cpp];
  // [ceres: examples/slam/pose_graph_3d]), submap 0 fixed and, unlike the original,
  // connected ([lidarslam-ros2: graph_based_slam_component.cpp], gauge).
  std::vector<Se2> FinalPoses() const {
    internal::PoseGraph2d graph;
    for (const Submap& s : submaps_) graph.AddNode(ProjectToSe2(s.T_world_submap));
    const Eigen::Matrix3d information = Eigen::Vector3d(1.0, 1.0, 0.25).asDiagonal();
    auto add = [&](int from, int to, const Eigen::Isometry3d& T_from_to) {
      internal::PoseGraphEdge e;
      e.from = from;
      e.to = to;
      e.T_from_to = ProjectToSe2(T_from_to);
      e.information = information;
      graph.AddEdge(e);
    };
    const int n = static_cast<int>(submaps_.size());
    for (int i = 1; i < n; ++i) {
      for (int j = std::max(0, i - options_.num_adjacent_pose_constraints); j < i; ++j) {
        add(j, i, submaps_[static_cast<size_t>(j)].T_world_submap.inverse() * submaps_[static_cast<size_t>(i)].T_world_submap);
      }
    }
    if (loop_edges_.empty()) {
      std::vector<Se2> poses;
      for (int i = 0; i < n; ++i) poses.push_back(graph.pose(i));
      return poses;
    }
    for (const LoopEdge& e : loop_edges_) add(e.from, e.to, e.T_from_to);
    graph.Optimise(options_.optimiser_iterations);
    std::vector<Se2> poses;
    for (int i = 0; i < n; ++i) poses.push_back(graph.pose(i));
    return poses;
  }

  ThesisOptions options_;
  double voxel_size_m_;
  internal::GicpMatcher front_gicp_;
  Eigen::Isometry3d T_world_robot_ = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d T_odom_previous_ = Eigen::Isometry3d::Identity();
  RecordSpool<PoseRecord> T_front_frame_{"thesis frame poses"};  // every frame's front-end pose, for VisitOptimisedTrajectory
  std::vector<Submap> submaps_;
  Cloud pending_world_m_;
  std::vector<LoopEdge> loop_edges_;
  int rejected_ = 0;
};

}  // namespace

std::unique_ptr<Estimator> MakeThesisEstimator(const ThesisOptions& options, double voxel_size_m) {
  if (!(voxel_size_m > 0.0)) throw std::invalid_argument("voxel size must be positive");
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("estimator 'thesis': " + why);
  return std::make_unique<ThesisEstimator>(voxel_size_m, options);
}

}  // namespace wb
