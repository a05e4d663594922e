#include "slam/core/core_estimator.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>

#include "slam/internal/keyframe_correction.h"
#include "slam/internal/odometry_scale.h"
#include "slam/internal/parameters.h"
#include "slam/internal/pose_graph.h"
#include "slam/internal/registration.h"
#include "slam/internal/se2.h"
#include "slam/internal/voxel_map.h"
#include "slam/place_recognition/place_recognition.h"

namespace wb {

namespace {

using internal::Cloud;

std::vector<internal::NamedParameter> Fields(CoreOptions& o) {
  return {{"keyframe_distance_m", &o.keyframe_distance_m},
          {"keyframe_rotation_rad", &o.keyframe_rotation_rad},
          {"node_voxel_m", &o.node_voxel_m},
          {"scan_end_gap_m", &o.scan_end_gap_m},
          {"scan_max_length_m", &o.scan_max_length_m},
          {"scan_min_points", &o.scan_min_points},
          {"loop_min_travel_gap_m", &o.loop_min_travel_gap_m},
          {"loop_search_radius_m", &o.loop_search_radius_m},
          {"loop_target_window_m", &o.loop_target_window_m},
          {"loop_max_candidates", &o.loop_max_candidates},
          {"loop_older_passes_in_turn", &o.loop_older_passes_in_turn},
          {"same_direction_only", &o.same_direction_only},
          {"loop_target_min_points", &o.loop_target_min_points},
          {"icp_coarse_correspondence_m", &o.icp_coarse_correspondence_m},
          {"icp_fine_correspondence_m", &o.icp_fine_correspondence_m},
          {"icp_max_iterations", &o.icp_max_iterations},
          {"inlier_distance_m", &o.inlier_distance_m},
          {"min_inlier_ratio", &o.min_inlier_ratio},
          {"max_inlier_rmse_m", &o.max_inlier_rmse_m},
          {"max_correction_m", &o.max_correction_m},
          {"max_correction_rad", &o.max_correction_rad},
          {"ambiguity_restarts", &o.ambiguity_restarts},
          {"ambiguity_tolerance_m", &o.ambiguity_tolerance_m},
          {"ambiguity_tolerance_rad", &o.ambiguity_tolerance_rad},
          {"ambiguity_inlier_fraction", &o.ambiguity_inlier_fraction},
          {"odom_sigma_along_per_m", &o.odom_sigma_along_per_m},
          {"odom_sigma_lateral_per_m", &o.odom_sigma_lateral_per_m},
          {"odom_sigma_yaw_per_rad", &o.odom_sigma_yaw_per_rad},
          {"odom_sigma_yaw_per_s", &o.odom_sigma_yaw_per_s},
          {"odom_bias_walk_radps_per_sqrt_s", &o.odom_bias_walk_radps_per_sqrt_s},
          {"odom_sigma_floor_m", &o.odom_sigma_floor_m},
          {"odom_sigma_floor_rad", &o.odom_sigma_floor_rad},
          {"loop_sigma_m", &o.loop_sigma_m},
          {"loop_sigma_rad", &o.loop_sigma_rad},
          {"loop_huber_scale", &o.loop_huber_scale},
          {"optimiser_iterations", &o.optimiser_iterations},
          {"merge_revisits", &o.merge_revisits},
          {"merge_lag_m", &o.merge_lag_m},
          {"merge_radius_m", &o.merge_radius_m},
          {"merge_max_yaw_rad", &o.merge_max_yaw_rad},
          {"merge_kept_passes", &o.merge_kept_passes},
          {"place_threshold", &o.place_threshold},
          {"place_window_frames", &o.place_window_frames},
          {"heading_drift_estimation", &o.heading_drift_estimation},
          {"heading_drift_window_s", &o.heading_drift_window_s},
          {"heading_drift_min_span_s", &o.heading_drift.min_span_s},
          {"scale_estimation", &o.scale_estimation},
          {"scale_refresh_change", &o.scale_refresh_change},
          {"scale_min_groups", &o.scale.min_groups},
          {"scale_group_min_whiskers", &o.scale.group_min_whiskers},
          {"scale_group_max_rms_m", &o.scale.group_max_rms_m},
          {"scale_min_free_frames", &o.scale.min_free_frames}};
}

// Odometry motion with its translation scaled by 'scale' (true per odometry distance).
Se2 Scaled(const Se2& T, double scale) { return {scale * T.x_m, scale * T.y_m, T.yaw_rad}; }

struct Node {
  int64_t id = 0;  // creation order; also the tag of its odometry edge in the pose graph
  Se2 T_odom_node;
  Se2 T_previous_node;     // raw odometry motion from the previous node
  bool reversing = false;  // driven backwards (odometry motion from the previous node)
  bool placed = false;     // in a scan that closed a loop: registered against an earlier pass
  Eigen::Isometry3d T_odom_node_3d = Eigen::Isometry3d::Identity();
  double travel_m = 0.0;  // odometry path length at the node
  double yaw_adjust_rad = 0.0;  // heading drift added to the motion from the previous node
  int64_t stamp_ns = 0;
  int first_frame = 0;
  // Contacts while the node was the latest, in its frame: records
  // [tips_first, tips_first + tips_count) of the core's tip spool.
  size_t tips_first = 0;
  size_t tips_count = 0;
  // With place recognition on: the super template of the window ending at the
  // node's first frame, and whether the whiskers touched anything in that frame.
  SuperTemplate place_template;
  bool place_touching = false;
};

// A node that left the live window (merge_lag_m behind the robot), in
// creation order: its pose is from now on T_world_host * T_host_node, with
// the host itself if it was kept, else the earlier pass's node it was merged into.
struct DecidedNode {
  int64_t id = 0;
  int first_frame = 0;
  Se2 T_odom_node;
  int64_t host_id = 0;
  Se2 T_host_node;
  size_t tips_first = 0;
  size_t tips_count = 0;
};

// What the heading-drift fit needs of a decided node (within heading_drift_window_s).
struct DecidedHeading {
  int64_t stamp_ns = 0;
  double previous_yaw_rad = 0.0;  // odometry turn from the node before
  double odom_yaw_rad = 0.0;
  int64_t host_id = 0;
  Se2 T_host_node;
};

SuperTemplateOptions PlaceTemplateOptions(const CoreOptions& o) {
  SuperTemplateOptions t;
  t.window_frames = o.place_window_frames;
  return t;
}

class CoreEstimator : public Estimator {
 public:
  CoreEstimator(double voxel_size_m, const CoreOptions& options)
      : options_(options),
        voxel_size_m_(voxel_size_m),
        open_node_tips_(options.node_voxel_m),
        scale_estimator_(options.scale),
        place_templates_(PlaceTemplateOptions(options)) {}

  std::string name() const override { return "core"; }

  Eigen::Isometry3d Process(const EstimatorFrame& frame) override {
    const Se2 T_odom_robot = ProjectToSe2(frame.T_odom_robot);
    const Se2 step = T_odom_frame_.size() == 0 ? Se2{} : last_odom_.inverse() * T_odom_robot;
    travel_m_ += step.translation().norm();
    last_odom_ = T_odom_robot;
    if (options_.scale_estimation) {
      touching_.clear();
      tip_forward_m_.clear();
      for (const TipObservation& tip : frame.contacts) {
        touching_.push_back(tip.whisker);
        tip_forward_m_.push_back(tip.tip_robot_m.x());
      }
      scale_estimator_.AddFrame(step.x_m, T_odom_robot.yaw_rad, touching_, tip_forward_m_);
    }
    const int frame_index = static_cast<int>(T_odom_frame_.size());
    T_odom_frame_.Append(ToPoseRecord(frame.T_odom_robot));
    if (PlaceRecognitionOn()) place_templates_.AddFrame(frame.readings);

    if (nodes_.empty()) {
      OpenNode(frame, T_odom_robot, frame_index);
    } else {
      const Node& last = nodes_.back();
      const Se2 T_last_robot = last.T_odom_node.inverse() * T_odom_robot;
      if (travel_m_ - last.travel_m >= options_.keyframe_distance_m ||
          std::abs(T_last_robot.yaw_rad) >= options_.keyframe_rotation_rad) {
        CloseNode();
        RefreshScale();
        OpenNode(frame, T_odom_robot, frame_index);
        MaybeCloseScan();
        DecideOldNodes();
      }
    }

    if (!frame.contacts.empty()) {
      Eigen::Isometry3d T_node_robot = nodes_.back().T_odom_node_3d.inverse() * frame.T_odom_robot;
      T_node_robot.translation().head<2>() *= scale_;
      for (const TipObservation& tip : frame.contacts) open_node_tips_.Insert(T_node_robot * tip.tip_robot_m);
      last_contact_travel_m_ = travel_m_;
      if (scan_first_node_ < 0) scan_first_node_ = static_cast<int>(nodes_.size()) - 1;
    }
    return LiftToIsometry3d(Correction(static_cast<int>(nodes_.size()) - 1)) * frame.T_odom_robot;
  }

  // Every node's tips, merged ones included, at the final poses.
  std::vector<Eigen::Vector3d> Map() const override {
    const internal::PoseGraph2d graph = FinalGraph();
    internal::VoxelMap map(voxel_size_m_);
    decided_.ForEach([&](const DecidedNode& d) {
      const Se2 T_world_node = DecidedPose(graph, d.host_id, d.T_host_node);
      for (const Eigen::Vector3d& p : TipsAt(d.tips_first, d.tips_count)) map.Insert(T_world_node * p);
    });
    for (size_t k = decided_live_; k < nodes_.size(); ++k) {
      const Se2& T_world_node = graph.pose(static_cast<int>(k));
      for (const Eigen::Vector3d& p : k + 1 == nodes_.size() ? open_node_tips_.Points() : NodeTips(k)) {
        map.Insert(T_world_node * p);
      }
    }
    return map.Points();
  }

  bool VisitOptimisedTrajectory(const std::function<void(const Eigen::Isometry3d&)>& visit) const override {
    const internal::PoseGraph2d graph = FinalGraph();
    RecordSpool<DecidedNode>::Reader decided = decided_.Read();
    size_t live = decided_live_;  // then the live window's nodes
    internal::CorrectFrames(
        T_odom_frame_,
        [&](internal::KeyframeCorrection* keyframe) {
          DecidedNode d;
          if (decided.Next(&d)) {
            *keyframe = {d.first_frame, DecidedPose(graph, d.host_id, d.T_host_node) * d.T_odom_node.inverse()};
            return true;
          }
          if (live == nodes_.size()) return false;
          *keyframe = {nodes_[live].first_frame,
                       graph.pose(static_cast<int>(live)) * nodes_[live].T_odom_node.inverse()};
          ++live;
          return true;
        },
        visit);
    return true;
  }

  std::vector<LoopClosure> AcceptedLoopClosures() const override { return accepted_; }
  int RejectedLoopClosures() const override { return rejected_; }
  nlohmann::json Parameters() const override {
    CoreOptions copy = options_;
    return internal::ParametersToJson(Fields(copy));
  }
  nlohmann::json Statistics() const override {
    return {{"loop_candidates_rejected", rejected_},
            {"loop_candidates_rejected_by_place_recognition", place_rejected_},
            {"nodes_made", next_id_},
            {"nodes_merged", merged_},
            {"graph_nodes", graph_.size()},
            {"graph_edges", graph_.edges().size()}};
  }

 private:
  bool PlaceRecognitionOn() const { return options_.place_threshold > 0.0; }

  // The graph with every odometry edge at the final scale estimate, solved:
  // the scale measured late in the run also corrects its start.
  internal::PoseGraph2d FinalGraph() const {
    internal::PoseGraph2d graph = graph_;
    const double scale = CurrentScale();
    if (scale != scale_) {
      RescaleOdometryEdges(scale, &graph);
      graph.Optimise(options_.optimiser_iterations);
    }
    return graph;
  }

  double CurrentScale() const { return options_.scale_estimation ? scale_estimator_.scale() : 1.0; }

  // The odometry edges still as made (tagged with their node's id); a merge re-expressed the others.
  void RescaleOdometryEdges(double scale, internal::PoseGraph2d* graph) const {
    for (size_t e = 0; e < graph->edges().size(); ++e) {
      const int64_t id = graph->edges()[e].tag;
      if (id >= 0) graph->set_measurement(e, OdometryMotion(nodes_[static_cast<size_t>(IndexOf(id))], scale));
    }
  }

  // A decided node's pose in 'graph': its host's, then its offset from the host.
  Se2 DecidedPose(const internal::PoseGraph2d& graph, int64_t host_id, const Se2& T_host_node) const {
    return graph.pose(IndexOf(host_id)) * T_host_node;
  }

  // The live node with this id (nodes_ is in id order).
  int IndexOf(int64_t id) const {
    const auto it = std::lower_bound(nodes_.begin(), nodes_.end(), id,
                                     [](const Node& node, int64_t value) { return node.id < value; });
    if (it == nodes_.end() || it->id != id) throw std::logic_error("core: node " + std::to_string(id) + " is gone");
    return static_cast<int>(it - nodes_.begin());
  }

  // The odometry edge's measurement into 'node': its odometry motion, scaled,
  // with the heading drift expected when it was made.
  static Se2 OdometryMotion(const Node& node, double scale) {
    Se2 motion = Scaled(node.T_previous_node, scale);
    motion.yaw_rad = NormalizeAngle(motion.yaw_rad + node.yaw_adjust_rad);
    return motion;
  }

  // Refits the heading drift on the nodes up to 'anchor' (which just closed a
  // loop) within heading_drift_window_s: the graph's heading there is held by
  // the loop closures. The samples run back over the live window's nodes, then
  // the decided ones (a merged node at its host's pose and offset).
  void UpdateHeadingDrift(int anchor) {
    if (!options_.heading_drift_estimation) return;
    const double end_s = static_cast<double>(nodes_[static_cast<size_t>(anchor)].stamp_ns) * 1e-9;
    std::vector<internal::HeadingDriftSample> samples;
    double turned_rad = 0.0;  // odometry heading change from the anchor back to the node
    const auto add = [&](int64_t stamp_ns, double previous_yaw_rad, double world_yaw_rad, double odom_yaw_rad) {
      const double stamp_s = static_cast<double>(stamp_ns) * 1e-9;
      if (stamp_s < end_s - options_.heading_drift_window_s) return false;
      samples.push_back({stamp_s, turned_rad, NormalizeAngle(world_yaw_rad - odom_yaw_rad)});
      turned_rad -= previous_yaw_rad;  // nodes are a fraction of a turn apart: no wrap
      return true;
    };
    bool more = true;
    for (int n = anchor; more && n >= static_cast<int>(decided_live_); --n) {
      const Node& node = nodes_[static_cast<size_t>(n)];
      more = add(node.stamp_ns, node.T_previous_node.yaw_rad, graph_.pose(n).yaw_rad, node.T_odom_node.yaw_rad);
    }
    for (auto d = decided_headings_.rbegin(); more && d != decided_headings_.rend(); ++d) {
      more = add(d->stamp_ns, d->previous_yaw_rad, DecidedPose(graph_, d->host_id, d->T_host_node).yaw_rad,
                 d->odom_yaw_rad);
    }
    std::reverse(samples.begin(), samples.end());
    for (size_t k = 1; k < samples.size(); ++k) {  // unwrap: neighbours differ by far less than pi
      samples[k].correction_rad =
          samples[k - 1].correction_rad + NormalizeAngle(samples[k].correction_rad - samples[k - 1].correction_rad);
    }
    heading_drift_ = internal::FitHeadingDrift(samples, options_.heading_drift);
  }

  // Adopts a changed scale estimate into the live graph (a few times per run).
  void RefreshScale() {
    const double scale = CurrentScale();
    if (std::abs(scale - scale_) < options_.scale_refresh_change) return;
    scale_ = scale;
    RescaleOdometryEdges(scale_, &graph_);
    graph_.Optimise(options_.optimiser_iterations);
  }

  // World-from-odometry correction at node k.
  Se2 Correction(int k) const { return graph_.pose(k) * nodes_[static_cast<size_t>(k)].T_odom_node.inverse(); }

  void OpenNode(const EstimatorFrame& frame, const Se2& T_odom_robot, int frame_index) {
    Node node;
    node.id = next_id_++;
    node.T_odom_node = T_odom_robot;
    node.T_odom_node_3d = frame.T_odom_robot;
    node.travel_m = travel_m_;
    node.stamp_ns = frame.stamp_ns;
    node.first_frame = frame_index;
    if (PlaceRecognitionOn()) {
      node.place_template = place_templates_.Current();
      node.place_touching = !frame.contacts.empty();
    }
    if (nodes_.empty()) {
      graph_.AddNode(T_odom_robot);  // world = odometry frame at the start
    } else {
      const Node& prev = nodes_.back();
      const int prev_index = static_cast<int>(nodes_.size()) - 1;
      const Se2 T_prev_node = prev.T_odom_node.inverse() * T_odom_robot;
      node.T_previous_node = T_prev_node;
      node.reversing = T_prev_node.x_m < 0.0;
      if (heading_drift_.fitted) {
        node.yaw_adjust_rad = heading_drift_.rate_radps * static_cast<double>(node.stamp_ns - prev.stamp_ns) * 1e-9 +
                              heading_drift_.per_turn * T_prev_node.yaw_rad;
      }
      graph_.AddNode(graph_.pose(prev_index) * OdometryMotion(node, scale_));
      internal::PoseGraphEdge edge;
      edge.from = prev_index;
      edge.to = prev_index + 1;
      edge.T_from_to = OdometryMotion(node, scale_);
      edge.tag = node.id;
      edge.information = OdometryInformation(T_prev_node, node.travel_m - prev.travel_m,
                                             static_cast<double>(node.stamp_ns - prev.stamp_ns) * 1e-9,
                                             static_cast<double>(node.stamp_ns - nodes_.front().stamp_ns) * 1e-9);
      graph_.AddEdge(edge);
    }
    nodes_.push_back(std::move(node));
    open_node_tips_ = internal::VoxelMap(options_.node_voxel_m);
  }

  // The node's tips go to the spool: a node's tips are read again only when a
  // scan or a loop target covers it, and for the map.
  void CloseNode() {
    Node& node = nodes_.back();
    node.tips_first = tips_.size();
    for (const Eigen::Vector3d& p : open_node_tips_.Points()) tips_.Append({{p.x(), p.y(), p.z()}});
    node.tips_count = tips_.size() - node.tips_first;
  }

  Cloud NodeTips(size_t k) const { return TipsAt(nodes_[k].tips_first, nodes_[k].tips_count); }

  Cloud TipsAt(size_t first, size_t count) const {
    tips_.ReadRange(first, count, &tip_records_);
    Cloud tips_node_m;
    tips_node_m.reserve(tip_records_.size());
    for (const TipRecord& r : tip_records_) tips_node_m.emplace_back(r.xyz[0], r.xyz[1], r.xyz[2]);
    return tips_node_m;
  }

  // Diagonal covariance in the earlier node's frame: along and across the
  // robot's heading, and yaw (gyro scale error on the turn, the bias, which
  // walks from its start value, over time; 'run_s' is the run time at the node).
  Eigen::Matrix3d OdometryInformation(const Se2& T_ab, double travel_m, double dt_s, double run_s) const {
    const double along_m = std::max(options_.odom_sigma_floor_m, options_.odom_sigma_along_per_m * travel_m);
    const double lateral_m = std::max(options_.odom_sigma_floor_m, options_.odom_sigma_lateral_per_m * travel_m);
    const double bias_radps =
        std::sqrt(options_.odom_sigma_yaw_per_s * options_.odom_sigma_yaw_per_s +
                  options_.odom_bias_walk_radps_per_sqrt_s * options_.odom_bias_walk_radps_per_sqrt_s * run_s);
    const double yaw_rad = std::max(options_.odom_sigma_floor_rad,
                                    options_.odom_sigma_yaw_per_rad * std::abs(T_ab.yaw_rad) + bias_radps * dt_s);
    Eigen::Matrix3d information = Eigen::Matrix3d::Zero();
    information(0, 0) = 1.0 / (along_m * along_m);
    information(1, 1) = 1.0 / (lateral_m * lateral_m);
    information(2, 2) = 1.0 / (yaw_rad * yaw_rad);
    return information;
  }

  // Called once a node is closed: ends the contact episode after a
  // contact-free stretch (or when it grew too long) and tries to close loops with it.
  void MaybeCloseScan() {
    if (scan_first_node_ < 0) return;
    const int last_closed = static_cast<int>(nodes_.size()) - 2;
    const bool ended = travel_m_ - last_contact_travel_m_ >= options_.scan_end_gap_m;
    const bool too_long = travel_m_ - nodes_[static_cast<size_t>(scan_first_node_)].travel_m >= options_.scan_max_length_m;
    if (!ended && !too_long) return;
    const int first = scan_first_node_;
    scan_first_node_ = -1;
    int anchor = last_closed;
    while (anchor > first && nodes_[static_cast<size_t>(anchor)].tips_count == 0) --anchor;
    // Node poses along the episode from the scaled odometry, then in the anchor's frame.
    std::vector<Se2> T_first_node(1);
    for (int n = first + 1; n <= last_closed; ++n) {
      T_first_node.push_back(T_first_node.back() * Scaled(nodes_[static_cast<size_t>(n)].T_previous_node, scale_));
    }
    const Se2 T_anchor_first = T_first_node[static_cast<size_t>(anchor - first)].inverse();
    Cloud scan_anchor_m;
    for (int n = first; n <= last_closed; ++n) {
      const Se2 T_anchor_node = T_anchor_first * T_first_node[static_cast<size_t>(n - first)];
      for (const Eigen::Vector3d& p : NodeTips(static_cast<size_t>(n))) scan_anchor_m.push_back(T_anchor_node * p);
    }
    if (static_cast<int>(scan_anchor_m.size()) < options_.scan_min_points) return;
    if (TryLoopClosures(anchor, first, last_closed, scan_anchor_m)) {
      graph_.Optimise(options_.optimiser_iterations);
      UpdateHeadingDrift(anchor);
    }
  }

  // Nodes leave the live window merge_lag_m of travel after they were made
  // (not while in the open scan). One covering ground an earlier pass mapped
  // is merged into that pass's node; the others stay as the map's nodes.
  void DecideOldNodes() {
    while (decided_live_ + 1 < nodes_.size()) {
      const size_t w = decided_live_;
      const Node& node = nodes_[w];
      if (travel_m_ - node.travel_m < options_.merge_lag_m) break;
      if (scan_first_node_ >= 0 && static_cast<int>(w) >= scan_first_node_) break;
      const int host = options_.merge_revisits ? CoveringNode(w) : -1;
      // A merged node keeps its pose relative to the host from now on: not
      // before a loop closure at or after it has placed it.
      if (host >= 0 && node.id > last_anchor_id_) break;
      DecidedNode decided;
      decided.id = node.id;
      decided.first_frame = node.first_frame;
      decided.T_odom_node = node.T_odom_node;
      decided.tips_first = node.tips_first;
      decided.tips_count = node.tips_count;
      decided.host_id = node.id;
      if (host >= 0) {
        decided.host_id = nodes_[static_cast<size_t>(host)].id;
        decided.T_host_node = graph_.pose(host).inverse() * graph_.pose(static_cast<int>(w));
      }
      decided_headings_.push_back(
          {node.stamp_ns, node.T_previous_node.yaw_rad, node.T_odom_node.yaw_rad, decided.host_id, decided.T_host_node});
      decided_.Append(decided);
      if (host < 0) {
        ++decided_live_;
        continue;
      }
      // A node its own scan registered joins the host, its offset known to
      // the loop edges' precision (taken as exact, the offsets fed each pass's
      // guess back into the map: a shuttle's heading drifted pass by pass). A
      // node between such scans (or past the last, at a dead end) only links
      // its neighbours, so the map moves by measurements, not by a guess.
      if (node.placed || !graph_.RemoveChainNode(static_cast<int>(w))) {
        graph_.MergeNode(static_cast<int>(w), host, LoopCovariance());
      }
      nodes_.erase(nodes_.begin() + static_cast<std::ptrdiff_t>(w));
      if (scan_first_node_ >= 0) --scan_first_node_;
      ++merged_;
    }
    // Later anchors are live nodes, none older than the window's first.
    const int64_t keep_ns = nodes_[decided_live_].stamp_ns - static_cast<int64_t>(options_.heading_drift_window_s * 1e9);
    while (!decided_headings_.empty() && decided_headings_.front().stamp_ns < keep_ns) decided_headings_.pop_front();
  }

  // The nearest map node driven the same way within merge_radius_m and
  // merge_max_yaw_rad of live node w, if merge_kept_passes earlier passes
  // (told apart by NewPass) have one there; else -1.
  int CoveringNode(size_t w) const {
    const Node& node = nodes_[w];
    int best = -1;
    double best_m = std::numeric_limits<double>::infinity();
    int passes = 0;
    int previous = -1;
    for (size_t n = 0; n < decided_live_; ++n) {
      const Node& candidate = nodes_[n];
      if (node.travel_m - candidate.travel_m < options_.loop_min_travel_gap_m) break;
      if (candidate.reversing != node.reversing) continue;
      const Se2 T_candidate_node = graph_.pose(static_cast<int>(n)).inverse() * graph_.pose(static_cast<int>(w));
      const double distance_m = T_candidate_node.translation().norm();
      if (distance_m > options_.merge_radius_m || std::abs(T_candidate_node.yaw_rad) > options_.merge_max_yaw_rad) {
        continue;
      }
      if (previous < 0 || NewPass(previous, static_cast<int>(n))) ++passes;
      previous = static_cast<int>(n);
      if (distance_m < best_m) {
        best = static_cast<int>(n);
        best_m = distance_m;
      }
    }
    return passes >= options_.merge_kept_passes ? best : -1;
  }

  // Whether node n, the next one near a place after node 'previous', is on
  // another pass: more travel between them than a pass spends within the
  // search radius.
  bool NewPass(int previous, int n) const {
    return nodes_[static_cast<size_t>(n)].travel_m - nodes_[static_cast<size_t>(previous)].travel_m >
           2.0 * options_.loop_search_radius_m;
  }

  // The nearest node of each earlier pass within the search radius, most recent pass first.
  // 'turn' picks the older pass (loop_older_passes_in_turn): one more each scan.
  std::vector<int> LoopCandidates(int anchor, int scan_first, int turn) const {
    const Node& a = nodes_[static_cast<size_t>(anchor)];
    const Eigen::Vector2d p_a = graph_.pose(anchor).translation();
    std::vector<int> candidates;
    int best = -1;
    double best_distance_m = 0.0;
    int previous = -1;
    for (int n = 0; n < scan_first; ++n) {
      if (a.travel_m - nodes_[static_cast<size_t>(n)].travel_m < options_.loop_min_travel_gap_m) break;
      const double distance_m = (graph_.pose(n).translation() - p_a).norm();
      if (distance_m > options_.loop_search_radius_m) continue;
      // Masts trail behind their pivots, so an edge driven over the other way
      // leaves its tips elsewhere: only passes in the same direction compare.
      if (options_.same_direction_only && nodes_[static_cast<size_t>(n)].reversing != a.reversing) continue;
      if (previous >= 0 && NewPass(previous, n)) {
        candidates.push_back(best);
        best = -1;
      }
      if (best < 0 || distance_m < best_distance_m) {
        best = n;
        best_distance_m = distance_m;
      }
      previous = n;
    }
    if (best >= 0) candidates.push_back(best);
    std::reverse(candidates.begin(), candidates.end());
    const int tested = options_.loop_max_candidates;
    if (static_cast<int>(candidates.size()) > tested) {
      // candidates[tested - 1 ..] are the older passes; one of them, in turn.
      const size_t older = candidates.size() - static_cast<size_t>(tested) + 1;
      if (options_.loop_older_passes_in_turn && tested > 0) {
        candidates[static_cast<size_t>(tested - 1)] =
            candidates[static_cast<size_t>(tested - 1) + static_cast<size_t>(turn) % older];
      }
      candidates.resize(static_cast<size_t>(tested));
    }
    return candidates;
  }

  // The target pass of a candidate: the nodes within loop_target_window_m of travel of it.
  bool InTargetWindow(int candidate, int n) const {
    return std::abs(nodes_[static_cast<size_t>(n)].travel_m - nodes_[static_cast<size_t>(candidate)].travel_m) <=
           options_.loop_target_window_m;
  }

  Cloud TargetAround(int candidate, int scan_first) const {
    const Se2 T_candidate_world = graph_.pose(candidate).inverse();
    Cloud target_m;
    for (int n = 0; n < scan_first; ++n) {
      if (!InTargetWindow(candidate, n)) continue;
      const Se2 T_candidate_node = T_candidate_world * graph_.pose(n);
      for (const Eigen::Vector3d& p : NodeTips(static_cast<size_t>(n))) target_m.push_back(T_candidate_node * p);
    }
    return target_m;
  }

  internal::Icp2dOptions IcpOptions() const {
    internal::Icp2dOptions icp;
    icp.max_correspondence_m = {options_.icp_coarse_correspondence_m,
                                0.5 * (options_.icp_coarse_correspondence_m + options_.icp_fine_correspondence_m),
                                options_.icp_fine_correspondence_m};
    icp.max_iterations = options_.icp_max_iterations;
    icp.inlier_distance_m = options_.inlier_distance_m;
    return icp;
  }

  bool GoodFit(const internal::Icp2dResult& r) const {
    return r.converged && r.inlier_ratio >= options_.min_inlier_ratio && r.inlier_rmse_m <= options_.max_inlier_rmse_m;
  }

  bool Plausible(const Se2& guess, const Se2& fit) const {
    const Se2 correction = guess.inverse() * fit;
    return correction.translation().norm() <= options_.max_correction_m &&
           std::abs(correction.yaw_rad) <= options_.max_correction_rad;
  }

  // Within the plausible correction region around the guess there must be
  // one good fit: ICP restarted on two rings around the guess and turned
  // either way by max_correction_rad must not end in another fit about as
  // good. A repeated pattern (boxes of one size along a track), a direction
  // without structure (a scan along a wall) or a scan too small to fix its
  // heading fails this.
  bool Ambiguous(internal::ScanMatcher2d& matcher, const Cloud& scan, const Se2& guess,
                 const internal::Icp2dResult& best, const internal::Icp2dOptions& icp) const {
    if (options_.ambiguity_restarts <= 0) return false;
    std::vector<Se2> starts = {guess * Se2{0.0, 0.0, options_.max_correction_rad},
                               guess * Se2{0.0, 0.0, -options_.max_correction_rad}};
    for (const double radius_m : {0.5 * options_.max_correction_m, options_.max_correction_m}) {
      for (int k = 0; k < options_.ambiguity_restarts; ++k) {
        const double angle_rad = 2.0 * M_PI * k / options_.ambiguity_restarts;
        starts.push_back(guess * Se2{radius_m * std::cos(angle_rad), radius_m * std::sin(angle_rad), 0.0});
      }
    }
    for (const Se2& start : starts) {
      const internal::Icp2dResult rival = matcher.Align(scan, start, icp);
      if (!rival.converged || rival.inlier_ratio < options_.ambiguity_inlier_fraction * best.inlier_ratio ||
          rival.inlier_rmse_m > options_.max_inlier_rmse_m || !Plausible(guess, rival.T_target_source)) {
        continue;
      }
      const Se2 difference = best.T_target_source.inverse() * rival.T_target_source;
      if (difference.translation().norm() > options_.ambiguity_tolerance_m ||
          std::abs(difference.yaw_rad) > options_.ambiguity_tolerance_rad) {
        return true;
      }
    }
    return false;
  }

  // The best difference score (eq. 1) between a touching template of the scan
  // (nodes scan_first..scan_last) and one of the candidate's target pass.
  // Every pair, as eq. 2 takes the best of the memory: scan and target line up
  // only within the drift correction (up to max_correction_m, two or three
  // nodes), so the node at the scan node's place can be anywhere in the
  // target. Touching templates only: a whisker at rest reads the same
  // everywhere, so two contact-free templates would match at any two places.
  // +infinity when either side has none (nothing recognised).
  double PlaceScore(int scan_first, int scan_last, int candidate) const {
    double best = std::numeric_limits<double>::infinity();
    for (int s = scan_first; s <= scan_last; ++s) {
      const Node& scan_node = nodes_[static_cast<size_t>(s)];
      if (!scan_node.place_touching) continue;
      for (int n = 0; n < scan_first; ++n) {
        const Node& target_node = nodes_[static_cast<size_t>(n)];
        if (!target_node.place_touching || !InTargetWindow(candidate, n)) continue;
        best = std::min(best, DifferenceScore(scan_node.place_template, target_node.place_template));
      }
    }
    return best;
  }

  bool TryLoopClosures(int anchor, int scan_first, int scan_last, const Cloud& scan_anchor_m) {
    bool added = false;
    const internal::Icp2dOptions icp = IcpOptions();
    for (const int candidate : LoopCandidates(anchor, scan_first, scans_tried_++)) {
      const Cloud target = TargetAround(candidate, scan_first);
      if (static_cast<int>(target.size()) < options_.loop_target_min_points) continue;
      // Before ICP, which costs far more.
      if (PlaceRecognitionOn() && PlaceScore(scan_first, scan_last, candidate) > options_.place_threshold) {
        ++rejected_;
        ++place_rejected_;
        continue;
      }
      const Se2 guess = graph_.pose(candidate).inverse() * graph_.pose(anchor);
      internal::ScanMatcher2d matcher(target);
      const internal::Icp2dResult fit = matcher.Align(scan_anchor_m, guess, icp);
      if (!GoodFit(fit) || !Plausible(guess, fit.T_target_source) ||
          Ambiguous(matcher, scan_anchor_m, guess, fit, icp)) {
        ++rejected_;
        continue;
      }
      internal::PoseGraphEdge edge;
      edge.from = candidate;
      edge.to = anchor;
      edge.T_from_to = fit.T_target_source;
      edge.information = LoopCovariance().inverse();
      edge.huber_scale = options_.loop_huber_scale;
      graph_.AddEdge(edge);
      accepted_.push_back(LoopClosureBetween(candidate, anchor, fit.T_target_source));
      last_anchor_id_ = nodes_[static_cast<size_t>(anchor)].id;
      for (int n = scan_first; n <= scan_last; ++n) nodes_[static_cast<size_t>(n)].placed = true;
      added = true;
    }
    return added;
  }

  Eigen::Matrix3d LoopCovariance() const {
    const double sigma_m2 = options_.loop_sigma_m * options_.loop_sigma_m;
    return Eigen::Vector3d(sigma_m2, sigma_m2, options_.loop_sigma_rad * options_.loop_sigma_rad).asDiagonal();
  }

  // The measured planar pose with the odometry's height and tilt between the two nodes.
  LoopClosure LoopClosureBetween(int from, int to, const Se2& T_from_to) const {
    const Node& f = nodes_[static_cast<size_t>(from)];
    const Node& t = nodes_[static_cast<size_t>(to)];
    const Eigen::Isometry3d T_world_from = LiftToIsometry3d(Correction(from)) * f.T_odom_node_3d;
    const Se2 T_world_to = graph_.pose(from) * T_from_to;
    const Eigen::Isometry3d T_world_to_3d =
        LiftToIsometry3d(T_world_to * t.T_odom_node.inverse()) * t.T_odom_node_3d;
    LoopClosure closure;
    closure.from_stamp_ns = f.stamp_ns;
    closure.to_stamp_ns = t.stamp_ns;
    closure.T_from_to = T_world_from.inverse() * T_world_to_3d;
    return closure;
  }

  CoreOptions options_;
  double voxel_size_m_;
  RecordSpool<PoseRecord> T_odom_frame_{"core frame odometry"};  // every frame's, for VisitOptimisedTrajectory
  std::vector<Node> nodes_;
  struct TipRecord {
    double xyz[3];
  };
  RecordSpool<TipRecord> tips_{"core keyframe tips"};  // every closed node's, in node order
  RecordSpool<DecidedNode> decided_{"core decided nodes"};
  size_t decided_live_ = 0;  // nodes_[0, decided_live_) are the map's; the rest is the live window
  std::deque<DecidedHeading> decided_headings_;  // the decided nodes within heading_drift_window_s
  int64_t next_id_ = 0;
  int64_t last_anchor_id_ = -1;  // the latest node an accepted loop closure ends at
  int merged_ = 0;
  mutable std::vector<TipRecord> tip_records_;        // NodeTips' buffer
  internal::VoxelMap open_node_tips_;
  internal::PoseGraph2d graph_;
  Se2 last_odom_;
  double travel_m_ = 0.0;
  internal::HeadingDrift heading_drift_;  // applied to new nodes' odometry edges
  double last_contact_travel_m_ = 0.0;
  int scan_first_node_ = -1;
  std::vector<LoopClosure> accepted_;
  int rejected_ = 0;
  int place_rejected_ = 0;  // of rejected_, by place recognition
  int scans_tried_ = 0;     // scans tested for loop closures so far
  internal::OdometryScaleEstimator scale_estimator_;
  double scale_ = 1.0;  // true per odometry distance in the live graph's edges
  std::vector<int> touching_;
  std::vector<double> tip_forward_m_;
  SuperTemplateBuilder place_templates_;  // fed every frame while place recognition is on
};

}  // namespace

std::unique_ptr<Estimator> MakeCoreEstimator(double voxel_size_m, const nlohmann::json& overrides) {
  if (!(voxel_size_m > 0.0)) throw std::invalid_argument("voxel size must be positive");
  CoreOptions options;
  internal::ApplyOverrides("core", overrides, Fields(options));
  return std::make_unique<CoreEstimator>(voxel_size_m, options);
}

}  // namespace wb
