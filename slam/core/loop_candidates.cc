#include "slam/core/loop_candidates.h"

#include <algorithm>
#include <cmath>

#include "common/option_rules.h"

namespace wb {

bool LoopCandidateOptions::IsValid(std::string* why) const {
  return RequireNotNegative(loop_min_travel_gap_m, "loop_min_travel_gap_m", why) &&
         RequirePositive(loop_search_radius_m, "loop_search_radius_m", why) &&
         RequirePositive(loop_target_window_m, "loop_target_window_m", why) &&
         RequireAtLeast(loop_max_candidates, 0, "loop_max_candidates", why) &&
         RequireAtLeast(loop_target_min_points, 1, "loop_target_min_points", why);
}

namespace core {

bool NewPass(const std::vector<Node>& nodes, int previous, int n, const LoopCandidateOptions& options) {
  return nodes[static_cast<size_t>(n)].travel_m - nodes[static_cast<size_t>(previous)].travel_m >
         2.0 * options.loop_search_radius_m;
}

namespace {

// candidates (most recent pass first) cut to loop_max_candidates; the last
// kept is one of the older passes, in turn.
void KeepTested(int turn, const LoopCandidateOptions& options, std::vector<int>* candidates) {
  const int tested = options.loop_max_candidates;
  if (static_cast<int>(candidates->size()) <= tested) return;
  // candidates[tested - 1 ..] are the older passes; one of them, in turn.
  const size_t older = candidates->size() - static_cast<size_t>(tested) + 1;
  if (options.loop_older_passes_in_turn && tested > 0) {
    (*candidates)[static_cast<size_t>(tested - 1)] =
        (*candidates)[static_cast<size_t>(tested - 1) + static_cast<size_t>(turn) % older];
  }
  candidates->resize(static_cast<size_t>(tested));
}

}  // namespace

std::vector<int> LoopCandidates(const NodeGraph& g, int anchor, int scan_first, int turn,
                                const LoopCandidateOptions& options) {
  const Node& a = g.nodes[static_cast<size_t>(anchor)];
  const Eigen::Vector2d p_a = g.graph.pose(anchor).translation();
  std::vector<int> candidates;
  int best = -1;
  double best_distance_m = 0.0;
  int previous = -1;
  for (int n = 0; n < scan_first; ++n) {
    if (a.travel_m - g.nodes[static_cast<size_t>(n)].travel_m < options.loop_min_travel_gap_m) break;
    const double distance_m = (g.graph.pose(n).translation() - p_a).norm();
    if (distance_m > options.loop_search_radius_m) continue;
    if (options.same_direction_only && g.nodes[static_cast<size_t>(n)].reversing != a.reversing) continue;
    if (previous >= 0 && NewPass(g.nodes, previous, n, options)) {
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
  KeepTested(turn, options, &candidates);
  return candidates;
}

bool InTargetWindow(const std::vector<Node>& nodes, int candidate, int n, const LoopCandidateOptions& options) {
  return std::abs(nodes[static_cast<size_t>(n)].travel_m - nodes[static_cast<size_t>(candidate)].travel_m) <=
         options.loop_target_window_m;
}

internal::Cloud TargetAround(const NodeGraph& g, const TipStore& tips, int candidate, int scan_first,
                             const LoopCandidateOptions& options) {
  const Se2 T_candidate_world = g.graph.pose(candidate).inverse();
  internal::Cloud target_m;
  for (int n = 0; n < scan_first; ++n) {
    if (!InTargetWindow(g.nodes, candidate, n, options)) continue;
    const Se2 T_candidate_node = T_candidate_world * g.graph.pose(n);
    for (const Eigen::Vector3d& p : tips.NodeTips(g.nodes[static_cast<size_t>(n)])) {
      target_m.push_back(T_candidate_node * p);
    }
  }
  return target_m;
}

}  // namespace core
}  // namespace wb
