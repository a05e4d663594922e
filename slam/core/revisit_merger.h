#pragma once

// Stage 6 of "core": revisits merged (a reduced pose graph, Johannsson et al.,
// ICRA 2013). Nodes leave the live window merge_lag_m of travel after they
// were made; one that lies on ground an earlier pass mapped is merged into
// that pass's nearest node driven the same way: it keeps its pose relative to
// that node, its edges move onto it and fuse with those of earlier revisits,
// and its tips stay in the map. So the graph grows with the ground covered,
// not with the run. The others stay as the map's nodes.

#include <cstdint>
#include <functional>
#include <string>

#include "common/fields.h"
#include "slam/core/loop_candidates.h"
#include "slam/core/node_graph.h"
#include "slam/core/scan_builder.h"

namespace wb {

struct RevisitMergeOptions {
  bool merge_revisits = true;  // false keeps every node (a full pose graph)
  // After the loop closures of the scan the node is in: a scan ends within
  // scan_max_length_m + scan_end_gap_m (1.8 m) of its first node, and the next
  // box's scan is tried within about as much again.
  double merge_lag_m = 4.0;
  double merge_radius_m = 0.25;    // keyframe_distance_m: a pass's nodes are this far apart
  double merge_max_yaw_rad = 0.3;  // beyond, the whiskers face other ground (keyframe_rotation_rad 0.2 per node)
  int merge_kept_passes = 1;       // the first pass of a place is its map

  template <class V>
  void Visit(V& v) {
    v(WB_FIELD(merge_revisits, "merge nodes on mapped ground into the earlier pass's; false: a full pose graph"));
    v(WB_FIELD(merge_lag_m, "travel after which a node leaves the live window"));
    v(WB_FIELD(merge_radius_m, "distance of the node it merges into"));
    v(WB_FIELD(merge_max_yaw_rad, "heading difference to the node it merges into"));
    v(WB_FIELD(merge_kept_passes, "passes of a place kept in the graph before later ones merge"));
  }
  bool IsValid(std::string* why) const;
};

namespace core {

class RevisitMerger {
 public:
  // 'passes' tells passes apart (NewPass) and keeps a node's own pass out (loop_min_travel_gap_m).
  RevisitMerger(const RevisitMergeOptions& options, const LoopCandidateOptions& passes)
      : options_(options), passes_(passes) {}

  // Decides the nodes that left the live window at this travel (not while in
  // the open scan, and a merged one not before a loop closure at or after it,
  // the latest ending at last_anchor_id, has placed it), calling 'decided' for
  // each before the graph changes.
  void DecideOldNodes(double travel_m, int64_t last_anchor_id, const Eigen::Matrix3d& loop_covariance,
                      const std::function<void(const Node&, const DecidedNode&)>& decided, NodeGraph* g,
                      ScanBuilder* scans);
  // The nearest map node driven the same way within merge_radius_m and
  // merge_max_yaw_rad of live node w, if merge_kept_passes earlier passes
  // have one there; else -1.
  int CoveringNode(const NodeGraph& g, size_t w) const;
  int merged() const { return merged_; }

 private:
  RevisitMergeOptions options_;
  LoopCandidateOptions passes_;
  int merged_ = 0;
};

}  // namespace core
}  // namespace wb
