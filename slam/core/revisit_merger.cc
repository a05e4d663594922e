#include "slam/core/revisit_merger.h"

#include <cmath>
#include <limits>

#include "common/option_rules.h"

namespace wb {

bool RevisitMergeOptions::IsValid(std::string* why) const {
  return RequireNotNegative(merge_lag_m, "merge_lag_m", why) &&
         RequireNotNegative(merge_radius_m, "merge_radius_m", why) &&
         RequireNotNegative(merge_max_yaw_rad, "merge_max_yaw_rad", why) &&
         RequireAtLeast(merge_kept_passes, 1, "merge_kept_passes", why);
}

namespace core {

void RevisitMerger::DecideOldNodes(double travel_m, int64_t last_anchor_id, const Eigen::Matrix3d& loop_covariance,
                                   const std::function<void(const Node&, const DecidedNode&)>& decided_node,
                                   NodeGraph* g, ScanBuilder* scans) {
  while (g->decided_live + 1 < g->nodes.size()) {
    const size_t w = g->decided_live;
    const Node& node = g->nodes[w];
    if (travel_m - node.travel_m < options_.merge_lag_m) break;
    if (scans->open_first() >= 0 && static_cast<int>(w) >= scans->open_first()) break;
    const int host = options_.merge_revisits ? CoveringNode(*g, w) : -1;
    // A merged node keeps its pose relative to the host from now on: not
    // before a loop closure at or after it has placed it.
    if (host >= 0 && node.id > last_anchor_id) break;
    DecidedNode decided;
    decided.id = node.id;
    decided.first_frame = node.first_frame;
    decided.T_odom_node = node.T_odom_node;
    decided.tips_first = node.tips_first;
    decided.tips_count = node.tips_count;
    decided.host_id = node.id;
    if (host >= 0) {
      decided.host_id = g->nodes[static_cast<size_t>(host)].id;
      decided.T_host_node = g->graph.pose(host).inverse() * g->graph.pose(static_cast<int>(w));
    }
    decided_node(node, decided);
    if (host < 0) {
      ++g->decided_live;
      continue;
    }
    // A node its own scan registered joins the host, its offset known to
    // the loop edges' precision (taken as exact, the offsets fed each pass's
    // guess back into the map: a shuttle's heading drifted pass by pass). A
    // node between such scans (or past the last, at a dead end) only links
    // its neighbours, so the map moves by measurements, not by a guess.
    if (node.placed || !g->graph.RemoveChainNode(static_cast<int>(w))) {
      g->graph.MergeNode(static_cast<int>(w), host, loop_covariance);
    }
    g->nodes.erase(g->nodes.begin() + static_cast<std::ptrdiff_t>(w));
    scans->NodeRemoved();
    ++merged_;
  }
}

int RevisitMerger::CoveringNode(const NodeGraph& g, size_t w) const {
  const Node& node = g.nodes[w];
  int best = -1;
  double best_m = std::numeric_limits<double>::infinity();
  int passes = 0;
  int previous = -1;
  for (size_t n = 0; n < g.decided_live; ++n) {
    const Node& candidate = g.nodes[n];
    if (node.travel_m - candidate.travel_m < passes_.loop_min_travel_gap_m) break;
    if (candidate.reversing != node.reversing) continue;
    const Se2 T_candidate_node = g.graph.pose(static_cast<int>(n)).inverse() * g.graph.pose(static_cast<int>(w));
    const double distance_m = T_candidate_node.translation().norm();
    if (distance_m > options_.merge_radius_m || std::abs(T_candidate_node.yaw_rad) > options_.merge_max_yaw_rad) {
      continue;
    }
    if (previous < 0 || NewPass(g.nodes, previous, static_cast<int>(n), passes_)) ++passes;
    previous = static_cast<int>(n);
    if (distance_m < best_m) {
      best = static_cast<int>(n);
      best_m = distance_m;
    }
  }
  return passes >= options_.merge_kept_passes ? best : -1;
}

}  // namespace core
}  // namespace wb
