#pragma once

// Stage 3 of "core": loop candidates (distance_loop_closure, range_of_searching_loop_closure of
// [lidarslam-ros2: graph_based_slam_component.cpp]). For a scan, the nearest node of each
// earlier pass driven the same way within the search radius of its anchor,
// and as the target each candidate's pass around it.

#include <string>
#include <vector>

#include "common/fields.h"
#include "slam/core/node_graph.h"
#include "slam/core/tip_store.h"

namespace wb {

struct LoopCandidateOptions {
  double loop_min_travel_gap_m = 4.0;  // > scan + target window, so a scan never meets its own pass
  double loop_search_radius_m = 1.0;   // around the current estimate; drift between passes stays below it
  // Target: the candidate pass within this travel either side; it must cover
  // a whole scan (scan_max_length_m) plus the correction (max_correction_m),
  // or a scan that runs past the target's end fits better one box off.
  double loop_target_window_m = 2.0;
  int loop_max_candidates = 3;  // passes tested per scan (hdl_graph_slam tests several)
  // Which: the most recent passes, and with this the last of them replaced by
  // an older pass, each in turn (one more each scan): recent passes alone copy
  // a drifted stretch forward (docs/performance.md).
  bool loop_older_passes_in_turn = true;
  // Masts trail behind their pivots: an edge driven over the other way leaves
  // its tips elsewhere.
  bool same_direction_only = true;
  int loop_target_min_points = 40;  // as scan_min_points: fewer tips constrain little

  template <class V>
  void Visit(V& v) {
    v(WB_FIELD(loop_min_travel_gap_m, "least travel back to an earlier pass"));
    v(WB_FIELD(loop_search_radius_m, "distance of a candidate node from the scan's anchor"));
    v(WB_FIELD(loop_target_window_m, "travel either side of the candidate that makes the target"));
    v(WB_FIELD(loop_max_candidates, "passes tested per scan"));
    v(WB_FIELD(loop_older_passes_in_turn, "the last candidate an older pass, each in turn"));
    v(WB_FIELD(same_direction_only, "only passes driven the same way (forward or reverse) as the scan"));
    v(WB_FIELD(loop_target_min_points, "fewest tips of a target"));
  }
  bool IsValid(std::string* why) const;
};

namespace core {

// Whether node n, the next one near a place after node 'previous', is on
// another pass: more travel between them than a pass spends within the
// search radius.
bool NewPass(const std::vector<Node>& nodes, int previous, int n, const LoopCandidateOptions& options);

// The nearest node of each earlier pass within the search radius of 'anchor'
// (nodes before scan_first), most recent pass first, at most
// loop_max_candidates; 'turn' picks the older pass (loop_older_passes_in_turn).
std::vector<int> LoopCandidates(const NodeGraph& g, int anchor, int scan_first, int turn,
                                const LoopCandidateOptions& options);

// The target pass of a candidate: the nodes within loop_target_window_m of travel of it.
bool InTargetWindow(const std::vector<Node>& nodes, int candidate, int n, const LoopCandidateOptions& options);

// The target pass's tips (nodes before scan_first) in the candidate's frame.
internal::Cloud TargetAround(const NodeGraph& g, const TipStore& tips, int candidate, int scan_first,
                             const LoopCandidateOptions& options);

}  // namespace core
}  // namespace wb
